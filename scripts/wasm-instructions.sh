#!/usr/bin/env bash
# wasm-instructions.sh [PKG_DIR] [N]: the instructions of one generation's evaluation (seed 1, generation 0,
# 256 × 10 × 100, no fixed evaluation: what `npm run bench:browser` times) in WebAssembly and natively, counted by
# valgrind, so a build or code change can be compared with the wasm / native ratio free of the machine's load.
# WebAssembly: scripts/wasm-generation.mjs under Node with V8's optimising compiler only (--no-liftoff: what
# Chromium runs once a function has tiered up; Node's V8 is older than Chromium's, so the ratio is a proxy).
# Native: examples/generation_time (one thread). Each side is run with 1 and 1 + N generations (N default 4); the
# difference over N is one generation, the set-up and compilation cancelling out. Needs valgrind, node, a built
# PKG_DIR (default pkg/, bash scripts/build-wasm.sh). About 2 minutes.
set -euo pipefail
cd "$(dirname "$0")/.."
export PATH="$HOME/.cargo/bin:$PATH"
pkg=${1:-pkg}
n=${2:-4}
target_dir=${CARGO_TARGET_DIR:-target}
cargo build --release --example generation_time 2>/dev/null

# The instructions valgrind counted for the command "$@".
count() {
  valgrind --tool=cachegrind --cache-sim=no --smc-check=all --cachegrind-out-file=/dev/null "$@" 2>&1 \
    | sed -n 's/.*I *refs: *\([0-9,]*\).*/\1/p' | tr -d ,
}
node_flags=(--no-liftoff --no-wasm-tier-up --single-threaded)
w0=$(count node "${node_flags[@]}" scripts/wasm-generation.mjs "$pkg" 0)
w1=$(count node "${node_flags[@]}" scripts/wasm-generation.mjs "$pkg" "$n")
n0=$(count "$target_dir/release/examples/generation_time" random 1)
n1=$(count "$target_dir/release/examples/generation_time" random $((n + 1)))
wasm=$(((w1 - w0) / n))
native=$(((n1 - n0) / n))
echo "wasm-instructions: one generation: wasm $wasm, native $native instructions, ratio $(awk "BEGIN { printf \"%.3f\", $wasm / $native }") ($pkg, N = $n)"
