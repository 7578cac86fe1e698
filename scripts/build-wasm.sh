#!/usr/bin/env bash
# build-wasm.sh: release-build the wasm lib and write the JS bindings to pkg/ (optimised by npm's wasm-opt if present).
set -euo pipefail
cd "$(dirname "$0")/.."
export PATH="$HOME/.cargo/bin:$PATH"
target_dir=${CARGO_TARGET_DIR:-target}

# The wasm-release profile (Cargo.toml): release, optimised for size, which V8 runs faster.
cargo build --profile wasm-release --lib --target wasm32-unknown-unknown
wasm-bindgen --target web --out-dir pkg "$target_dir/wasm32-unknown-unknown/wasm-release/predator_cga.wasm"

# Only npm's binaryen: Debian's wasm-opt (108) produces a wasm that crashes at page load.
opt=node_modules/.bin/wasm-opt
if [ -x "$opt" ]; then
  "$opt" -O3 pkg/predator_cga_bg.wasm -o pkg/predator_cga_bg.wasm
else
  echo "build-wasm: $opt missing, skipping wasm-opt"
fi
echo "build-wasm: $(wc -c < pkg/predator_cga_bg.wasm) bytes in pkg/predator_cga_bg.wasm"
