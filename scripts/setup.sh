#!/usr/bin/env bash
# setup.sh: install whatever this project's build and tests need and is missing (idempotent, quick when all present).
set -euo pipefail
cd "$(dirname "$0")/.."
export PATH="$HOME/.cargo/bin:$PATH"
say() { echo "setup: $*"; }
SUDO=; [ "$(id -u)" = 0 ] || SUDO=sudo

# Rust: wasm target, rustfmt, clippy.
rustup target list --installed | grep -qx wasm32-unknown-unknown \
  || { say "adding rust target wasm32-unknown-unknown"; rustup target add wasm32-unknown-unknown; }
components=$(rustup component list --installed)
for c in rustfmt clippy; do
  grep -q "^$c-" <<<"$components" || { say "adding rust component $c"; rustup component add "$c"; }
done

# wasm-bindgen CLI (and its test runner) of exactly the version in Cargo.lock.
want=
[ -f Cargo.lock ] && want=$(awk '$0 == "name = \"wasm-bindgen\"" { getline; gsub(/version = |"/, ""); print; exit }' Cargo.lock)
want=${want:-0.2.130}
have=$(wasm-bindgen --version 2>/dev/null | awk '{print $2}' || true)
if [ "$have" != "$want" ]; then
  say "installing wasm-bindgen-cli $want (have: ${have:-none}; takes ~4 min)"
  cargo install wasm-bindgen-cli --version "$want"
fi

# Debian Chromium + ChromeDriver for the browser and end-to-end tests.
if [ ! -x /usr/bin/chromium ] || [ ! -x /usr/bin/chromedriver ]; then
  say "installing chromium chromium-driver (apt)"
  $SUDO env DEBIAN_FRONTEND=noninteractive apt-get update -q
  $SUDO env DEBIAN_FRONTEND=noninteractive apt-get install -y -q chromium chromium-driver
fi

# poppler-utils (pdfinfo, pdftotext, pdftoppm) for the print test, which reads the page's PDF.
if ! command -v pdftoppm >/dev/null || ! command -v pdfinfo >/dev/null; then
  say "installing poppler-utils (apt)"
  $SUDO env DEBIAN_FRONTEND=noninteractive apt-get update -q
  $SUDO env DEBIAN_FRONTEND=noninteractive apt-get install -y -q poppler-utils
fi

# GNU parallel, for the sweep's test through it (tests/sweep.rs, docs/sweeps.md).
if ! command -v parallel >/dev/null 2>&1; then
  say "installing parallel (apt)"
  $SUDO env DEBIAN_FRONTEND=noninteractive apt-get update -q
  $SUDO env DEBIAN_FRONTEND=noninteractive apt-get install -y -q parallel
fi

# npm dev dependencies (playwright-core, sirv, binaryen), when node_modules is missing or stale.
if [ ! -d node_modules ] || { [ -f package-lock.json ] && [ package-lock.json -nt node_modules ]; }; then
  if [ -f package-lock.json ]; then say "npm ci"; npm ci --no-audit --no-fund; else say "npm install"; npm install --no-audit --no-fund; fi
  touch node_modules
fi

say "ok: wasm-bindgen $want, $(/usr/bin/chromium --version 2>/dev/null | head -1), node $(node --version) (${SECONDS}s)"
