#!/usr/bin/env bash
# Builds the browser module: crates/splitter-wasm → web/src/wasm/
#   1. cargo build --release --target wasm32-unknown-unknown -p splitter-wasm
#   2. wasm-bindgen --target web (CLI pinned to the crate's 0.2.130; installed
#      into $SPLITTER_TOOLS/wasm-bindgen-0.2.130 when missing, ~3.5 min once)
#   3. wasm-opt from the npm `binaryen` package (web/node_modules), in place
# Honours CARGO_TARGET_DIR (default ./target). Set SKIP_WASM_OPT=1 to skip 3.
# Prints the module's size at the end.
set -euo pipefail
cd "$(dirname "$0")/.."

WBG_VERSION=0.2.130
TOOLS="${SPLITTER_TOOLS:-$HOME/.cache/splitter-tools}"
WBG_ROOT="$TOOLS/wasm-bindgen-$WBG_VERSION"
WBG="$WBG_ROOT/bin/wasm-bindgen"
TARGET_DIR="${CARGO_TARGET_DIR:-$PWD/target}"
OUT=web/src/wasm
WASM_OPT=web/node_modules/.bin/wasm-opt

step() { printf '==> %s\n' "$*" >&2; }
started=$SECONDS

rustup target add wasm32-unknown-unknown >/dev/null 2>&1 || true

if ! "$WBG" --version 2>/dev/null | grep -qx "wasm-bindgen $WBG_VERSION"; then
    step "installing wasm-bindgen-cli $WBG_VERSION into $WBG_ROOT (once, a few minutes)"
    # Not --locked: the CLI's lock file does not build with this toolchain.
    cargo install wasm-bindgen-cli --version "$WBG_VERSION" --root "$WBG_ROOT" --force
fi

step "cargo build (wasm32-unknown-unknown, release)"
cargo build --release --target wasm32-unknown-unknown -p splitter-wasm
RAW="$TARGET_DIR/wasm32-unknown-unknown/release/splitter_wasm.wasm"

step "wasm-bindgen --target web → $OUT"
mkdir -p "$OUT"
"$WBG" --target web --out-dir "$OUT" "$RAW"

if [ "${SKIP_WASM_OPT:-0}" != 1 ]; then
    if [ ! -x "$WASM_OPT" ]; then
        step "installing web/ packages (binaryen)"
        (cd web && npm install --no-audit --no-fund)
    fi
    step "wasm-opt -O3"
    # rustc 1.95 emits these post-MVP features by default; wasm-opt must
    # accept them (and may use them).
    "$WASM_OPT" -O3 \
        --enable-bulk-memory --enable-nontrapping-float-to-int \
        --enable-sign-ext --enable-mutable-globals --enable-multivalue \
        --enable-reference-types \
        "$OUT/splitter_wasm_bg.wasm" -o "$OUT/splitter_wasm_bg.wasm"
fi

bytes=$(wc -c <"$OUT/splitter_wasm_bg.wasm")
step "done in $((SECONDS - started)) s: $OUT/splitter_wasm_bg.wasm is $bytes bytes"
