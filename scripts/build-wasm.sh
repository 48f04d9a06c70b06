#!/usr/bin/env bash
# Builds the raw wasm API module for the Node tests in web/tests-node/
# (docs/wasm-api.md; the simulator itself runs on the npm package, built by
# scripts/npm.sh): crates/splitter-wasm → target/wasm-api/
#   1. cargo build --release --target wasm32-unknown-unknown -p splitter-wasm
#   2. wasm-bindgen --target web (CLI pinned to the crate's 0.2.130; installed
#      by scripts/wasm-bindgen-cli.sh when missing, ~3.5 min once)
#   3. wasm-opt from the npm `binaryen` package (web/node_modules; binaryen
#      compiled to JS/wasm, single-threaded). Level $WASM_OPT_LEVEL, default
#      -O2: measured here, -O3 took 4× the CPU (194 s against 48 s) for a
#      module 0.4% smaller (2.314 against 2.324 MB) and no measurable speed-up
#      of strikes or physics steps; -O1 is 1.4% larger. SKIP_WASM_OPT=1 skips
#      this step for quick development builds (2.66 MB).
# Everything is built in $CARGO_TARGET_DIR/splitter-wasm-out (CARGO_TARGET_DIR
# defaults to ./target) and moved into target/wasm-api/ only at the end, so a
# test never sees half a build. Prints the module's size.
set -euo pipefail
cd "$(dirname "$0")/.."

TARGET_DIR="${CARGO_TARGET_DIR:-$PWD/target}"
OUT=target/wasm-api
WASM_OPT=web/node_modules/.bin/wasm-opt

step() { printf '==> %s\n' "$*" >&2; }
started=$SECONDS

rustup target add wasm32-unknown-unknown >/dev/null 2>&1 || true

WBG=$(bash scripts/wasm-bindgen-cli.sh)

step "cargo build (wasm32-unknown-unknown, release)"
cargo build --release --target wasm32-unknown-unknown -p splitter-wasm
RAW="$TARGET_DIR/wasm32-unknown-unknown/release/splitter_wasm.wasm"

STAGE="$TARGET_DIR/splitter-wasm-out"
step "wasm-bindgen --target web"
rm -rf "$STAGE"
mkdir -p "$STAGE" "$OUT"
"$WBG" --target web --out-dir "$STAGE" "$RAW"

if [ "${SKIP_WASM_OPT:-0}" != 1 ]; then
    if [ ! -x "$WASM_OPT" ]; then
        step "installing web/ packages (binaryen)"
        (cd web && npm ci --no-audit --no-fund)
    fi
    level="${WASM_OPT_LEVEL:--O2}"
    step "wasm-opt $level"
    # rustc 1.95 targets these post-MVP features by default (the module's
    # target_features section lists them too); wasm-opt must accept them.
    "$WASM_OPT" "$level" \
        --enable-bulk-memory --enable-nontrapping-float-to-int \
        --enable-sign-ext --enable-mutable-globals --enable-multivalue \
        --enable-reference-types \
        "$STAGE/splitter_wasm_bg.wasm" -o "$STAGE/splitter_wasm_bg.opt.wasm"
    mv "$STAGE/splitter_wasm_bg.opt.wasm" "$STAGE/splitter_wasm_bg.wasm"
fi

step "→ $OUT"
for f in splitter_wasm_bg.wasm splitter_wasm_bg.wasm.d.ts splitter_wasm.d.ts splitter_wasm.js; do
    cp "$STAGE/$f" "$OUT/.$f.tmp" && mv "$OUT/.$f.tmp" "$OUT/$f"
done

bytes=$(wc -c <"$OUT/splitter_wasm_bg.wasm")
step "done in $((SECONDS - started)) s: $OUT/splitter_wasm_bg.wasm is $bytes bytes"
