#!/usr/bin/env bash
# check.sh: the one check: setup, fmt, clippy (native + wasm), native tests, browser tests, wasm build, e2e tests.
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

# Every test target, built for wasm32 as `wasm-pack test` builds them (native-only files are gated off);
# the #[wasm_bindgen_test]s (tests/web.rs) run in headless Chromium.
step "browser tests (wasm32, headless chromium)"
CHROMEDRIVER=/usr/bin/chromedriver cargo test --target wasm32-unknown-unknown --tests

step "build wasm";          bash scripts/build-wasm.sh

step "e2e tests (node --test tests/e2e/)"
shopt -s nullglob  # node --test picks *.test.*, *-test.*, *_test.*, test-*.*, test.* files
e2e_files=(tests/e2e/*.test.* tests/e2e/*[-_]test.* tests/e2e/test-*.* tests/e2e/test.*)
if [ ${#e2e_files[@]} -gt 0 ]; then
  node --test tests/e2e/
else
  echo "SKIP (not yet present): no test files in tests/e2e/"
fi

echo; echo "=== check: all passed ==="
