#!/usr/bin/env bash
# check.sh: the one check: setup, fmt, clippy (native + wasm), native tests, wasm32 build of every target,
# wasm-pack test (browser tests), wasm build, e2e tests.
set -euo pipefail
cd "$(dirname "$0")/.."
export PATH="$HOME/.cargo/bin:$PATH"
step() { echo; echo "=== check: $* ==="; }

step setup;                 bash scripts/setup.sh
step "cargo fmt";           cargo fmt --all -- --check
step "clippy (native)";     cargo clippy --all-targets -- -D warnings
step "clippy (wasm32 lib)"; cargo clippy --lib --target wasm32-unknown-unknown -- -D warnings
step "cargo test (native)"; cargo test --all-targets; cargo test --doc

# A sweep as a Slurm job array on a one-node Slurm (tests/sweep_slurm.rs), where this runs as root.
if [ "$(id -u)" = 0 ]; then
  step "slurm (one node)";  bash scripts/slurm-one-node.sh && CGA_SLURM=1 cargo test --test sweep_slurm
fi

# What `wasm-pack test` builds, built for wasm32: the library, the binary, the examples and every test
# target (native-only ones are gated off), so a target that stops compiling for wasm32 fails here, by name.
# The benchmarks are native only (criterion), and wasm-pack test does not build them.
step "build for wasm32 (lib, bin, examples, tests)"; cargo test --target wasm32-unknown-unknown --no-run
# The rustwasm convention: the #[wasm_bindgen_test]s (tests/web*.rs) in headless Chromium.
step "wasm-pack test (headless chromium)"
wasm-pack test --headless --chrome --chromedriver "$(command -v chromedriver)"

step "npm run build (the wasm into pkg/, then dist/)"; npm run build
# The measuring scripts drive the binding as the page does (docs/performance.md): one generation under Node, so a
# change of the binding they use fails here, not when someone next measures.
step "the measuring scripts run (scripts/wasm-generation.mjs)"
node scripts/wasm-generation.mjs pkg 0

step "e2e tests (node --test tests/e2e/)"
shopt -s nullglob  # node --test picks *.test.*, *-test.*, *_test.*, test-*.*, test.* files
e2e_files=(tests/e2e/*.test.* tests/e2e/*[-_]test.* tests/e2e/test-*.* tests/e2e/test.*)
if [ ${#e2e_files[@]} -gt 0 ]; then
  node --test tests/e2e/
else
  echo "SKIP (not yet present): no test files in tests/e2e/"
fi

echo; echo "=== check: all passed ==="
