#!/usr/bin/env bash
# Installs what building and testing need on a fresh machine; quick when
# everything is already there. `make demo` and scripts/ci.sh call it.
#   scripts/setup.sh            Rust targets and components, web/ packages
#   scripts/setup.sh --browser  also Debian's chromium (for the browser tests)
# The wasm-bindgen CLI is installed by scripts/build-wasm.sh when missing.
set -euo pipefail
cd "$(dirname "$0")/.."

rustup component add rustfmt clippy >/dev/null
rustup target add wasm32-unknown-unknown wasm32-wasip1 >/dev/null

# web/node_modules follows web/package-lock.json exactly.
if [ ! -d web/node_modules ] || [ web/package-lock.json -nt web/node_modules/.package-lock.json ]; then
    (cd web && npm ci --no-audit --no-fund)
fi

if [ "${1:-}" = "--browser" ] && [ ! -x /usr/bin/chromium ]; then
    if [ "$(id -u)" = 0 ]; then SUDO=""; else SUDO="sudo"; fi
    $SUDO apt-get update -qq
    DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq chromium >/dev/null
fi
