#!/usr/bin/env bash
# Prints the path of the wasm-bindgen CLI pinned to the crate's version
# (0.2.130), installing it into $SPLITTER_TOOLS/wasm-bindgen-0.2.130 when
# missing (~3.5 min once; wasm-pack cannot be used here: it downloads
# binaries). Used by scripts/build-wasm.sh and scripts/npm.sh.
set -euo pipefail

WBG_VERSION=0.2.130
TOOLS="${SPLITTER_TOOLS:-$HOME/.cache/splitter-tools}"
WBG_ROOT="$TOOLS/wasm-bindgen-$WBG_VERSION"
WBG="$WBG_ROOT/bin/wasm-bindgen"

if ! "$WBG" --version 2>/dev/null | grep -qx "wasm-bindgen $WBG_VERSION"; then
    printf '==> installing wasm-bindgen-cli %s into %s (once, a few minutes)\n' "$WBG_VERSION" "$WBG_ROOT" >&2
    # Not --locked: the CLI's lock file does not build with this toolchain.
    cargo install wasm-bindgen-cli --version "$WBG_VERSION" --root "$WBG_ROOT" --force >&2
fi
echo "$WBG"
