#!/usr/bin/env bash
# Builds the npm package splitter-glass (packages/splitter-glass) into
# target/npm/splitter-glass-<version>.tgz, the output of `npm pack`:
#   1. cargo build --profile npm-core --target wasm32-unknown-unknown -p splitter-wasm
#      --no-default-features: the engine alone, without the physics World
#      (rapier3d), which the simulator's module (scripts/build-wasm.sh) has;
#      the profile (Cargo.toml) is release at opt-level 2 for the workspace's
#      crates and optimises the dependencies for size, in its own target
#      folder, so it never re-links the simulator's module
#   2. wasm-bindgen --target web --weak-refs (a FinalizationRegistry frees
#      what the garbage collector takes); CLI from scripts/wasm-bindgen-cli.sh
#   3. wasm-opt -O2 (npm `binaryen`, a devDependency of the package)
#   4. scripts/npm-inline.mjs: the module gzipped and inlined as base64 into
#      wasm/inline.js, and the glue's default `new URL(…wasm, import.meta.url)`
#      taken out (bundlers would look for a file that is not there)
#   5. tsc: src/*.ts → dist/*.js + .d.ts; the glue copied into dist/wasm/;
#      scripts/npm-strip-comments.mjs: the comments out of the .js files
#      (the docs stay in the .d.ts), about 6 KB less gzipped
#   6. npm pack
# Steps 1–4 run twice: for the core module (dist/wasm/) and for the physics
# module of `splitter-glass/physics` (dist/physics/wasm/): the same crate with
# its default feature `physics` (splitter-sim, rapier3d), a module of its own
# that the core entry never loads.
# Everything is staged in target/npm/package; the source tree is not
# written to except packages/splitter-glass/node_modules (npm ci, once) and
# packages/splitter-glass/dist (a copy of the built dist/, git-ignored), which
# the simulator's `"splitter-glass": "file:../packages/splitter-glass"`
# dependency links to.
# Prints the sizes of the module (raw and gzipped) and of the tarball.
set -euo pipefail
cd "$(dirname "$0")/.."

ROOT=$PWD
PKG=packages/splitter-glass
TARGET_DIR="${CARGO_TARGET_DIR:-$ROOT/target}"
OUT="$ROOT/target/npm"
STAGE="$OUT/package"
BINDGEN="$OUT/bindgen"
PHYSICS_BINDGEN="$OUT/bindgen-physics"

step() { printf '==> %s\n' "$*" >&2; }
started=$SECONDS

rustup target add wasm32-unknown-unknown >/dev/null 2>&1 || true
WBG=$(bash scripts/wasm-bindgen-cli.sh)

# node_modules/.package-lock.json is npm's record of what it installed.
if [ ! -f "$PKG/node_modules/.package-lock.json" ] ||
    [ "$PKG/package-lock.json" -nt "$PKG/node_modules/.package-lock.json" ]; then
    step "installing the package's build and test tools (npm ci: typescript, binaryen, vite, playwright-core)"
    (cd "$PKG" && npm ci --no-audit --no-fund)
fi

step "cargo build (wasm32-unknown-unknown, profile npm-core, no physics)"
cargo build --profile npm-core --target wasm32-unknown-unknown -p splitter-wasm --no-default-features
RAW="$TARGET_DIR/wasm32-unknown-unknown/npm-core/splitter_wasm.wasm"

step "wasm-bindgen --target web --weak-refs"
rm -rf "$BINDGEN" "$STAGE"
mkdir -p "$BINDGEN" "$STAGE"
"$WBG" --target web --weak-refs --out-dir "$BINDGEN" "$RAW"

# The post-MVP features rustc targets by default, as in scripts/build-wasm.sh.
wasm_opt() {
    "$PKG/node_modules/.bin/wasm-opt" -O2 \
        --enable-bulk-memory --enable-nontrapping-float-to-int \
        --enable-sign-ext --enable-mutable-globals --enable-multivalue \
        --enable-reference-types \
        "$1/splitter_wasm_bg.wasm" -o "$1/splitter_wasm_bg.opt.wasm"
}
step "wasm-opt -O2"
wasm_opt "$BINDGEN"

step "cargo build (wasm32-unknown-unknown, profile npm-module, physics) for splitter-glass/physics"
cargo build --profile npm-module --target wasm32-unknown-unknown -p splitter-wasm
RAW="$TARGET_DIR/wasm32-unknown-unknown/npm-module/splitter_wasm.wasm"
rm -rf "$PHYSICS_BINDGEN"
mkdir -p "$PHYSICS_BINDGEN"
"$WBG" --target web --weak-refs --out-dir "$PHYSICS_BINDGEN" "$RAW"
step "wasm-opt -O2 (physics)"
wasm_opt "$PHYSICS_BINDGEN"

step "staging $STAGE"
cp "$PKG/package.json" "$PKG/tsconfig.json" "$PKG/README.md" "$PKG/LICENSE-MIT" \
    "$PKG/LICENSE-APACHE" "$STAGE/"
cp -r "$PKG/src" "$STAGE/src"
mkdir -p "$STAGE/src/wasm"
node scripts/npm-inline.mjs "$BINDGEN" "$BINDGEN/splitter_wasm_bg.opt.wasm" "$STAGE/src/wasm"
mkdir -p "$STAGE/src/physics/wasm"
node scripts/npm-inline.mjs "$PHYSICS_BINDGEN" "$PHYSICS_BINDGEN/splitter_wasm_bg.opt.wasm" \
    "$STAGE/src/physics/wasm"

step "tsc"
# src/three imports `three` (types from @types/three): the package's own
# devDependencies, linked in for the compiler only (npm pack leaves
# node_modules out).
ln -sfn "$ROOT/$PKG/node_modules" "$STAGE/node_modules"
(cd "$STAGE" && "$ROOT/$PKG/node_modules/.bin/tsc" -p tsconfig.json)
rm "$STAGE/node_modules"
mkdir -p "$STAGE/dist/wasm"
cp "$STAGE"/src/wasm/*.js "$STAGE"/src/wasm/*.d.ts "$STAGE/dist/wasm/"
mkdir -p "$STAGE/dist/physics/wasm"
cp "$STAGE"/src/physics/wasm/*.js "$STAGE"/src/physics/wasm/*.d.ts "$STAGE/dist/physics/wasm/"
step "comments out of dist/**/*.js (the .d.ts keep the docs)"
node scripts/npm-strip-comments.mjs "$ROOT/$PKG/node_modules/typescript" "$STAGE/dist"

step "npm pack"
# The built package for web/'s file: link, swapped in whole.
rm -rf "$PKG/.dist.tmp"
cp -r "$STAGE/dist" "$PKG/.dist.tmp"
rm -rf "$PKG/dist"
mv "$PKG/.dist.tmp" "$PKG/dist"
(cd "$STAGE" && npm pack --pack-destination "$OUT" --silent >/dev/null)
version=$(node -p "require('$ROOT/$PKG/package.json').version")
TGZ="$OUT/splitter-glass-$version.tgz"

wasm_bytes=$(wc -c <"$BINDGEN/splitter_wasm_bg.opt.wasm")
wasm_gz=$(gzip -9 -c "$BINDGEN/splitter_wasm_bg.opt.wasm" | wc -c)
js_bytes=$(cat "$STAGE"/dist/*.js "$STAGE"/dist/wasm/*.js | wc -c)
js_gz=$(cat "$STAGE"/dist/*.js "$STAGE"/dist/wasm/*.js | gzip -9 -c | wc -c)
physics_bytes=$(wc -c <"$PHYSICS_BINDGEN/splitter_wasm_bg.opt.wasm")
physics_gz=$(gzip -9 -c "$PHYSICS_BINDGEN/splitter_wasm_bg.opt.wasm" | wc -c)
physics_js_bytes=$(cat "$STAGE"/dist/physics/*.js "$STAGE"/dist/physics/wasm/*.js | wc -c)
physics_js_gz=$(cat "$STAGE"/dist/physics/*.js "$STAGE"/dist/physics/wasm/*.js | gzip -9 -c | wc -c)
step "done in $((SECONDS - started)) s: $TGZ ($(wc -c <"$TGZ") bytes)"
step "  wasm module: $wasm_bytes bytes, $wasm_gz gzipped (-9)"
step "  all JS loaded on import (the module inlined gzipped, base64): $js_bytes bytes, $js_gz gzipped"
step "  physics wasm module (splitter-glass/physics): $physics_bytes bytes, $physics_gz gzipped (-9)"
step "  splitter-glass/physics's own JS (the physics module inlined): $physics_js_bytes bytes, $physics_js_gz gzipped"
