#!/usr/bin/env bash
# Everything CI checks, in order. `make test` runs this; so does `.ci/run`.
# Installs what it needs first (scripts/setup.sh: Rust targets, web/
# packages, Debian's chromium; scripts/build-wasm.sh: the wasm-bindgen CLI;
# scripts/python.sh: a Python venv with maturin, numpy, pytest, pyarrow,
# ray and tqdm from PyPI).
set -euo pipefail
cd "$(dirname "$0")/.."

START=$SECONDS
step() { printf '\n==> [%dm%02ds] %s\n' $(((SECONDS - START) / 60)) $(((SECONDS - START) % 60)) "$*"; }

step "setup"
bash scripts/setup.sh --browser
cargo --version

step "format"
cargo fmt --all -- --check

step "lint"
cargo clippy --workspace --all-targets -- -D warnings
# The npm package's core module: splitter-wasm without its physics.
cargo clippy -p splitter-wasm --no-default-features --all-targets -- -D warnings

step "docs"
RUSTDOCFLAGS="-D warnings" cargo doc --workspace --no-deps

step "tests (unit, property, statistics, goldens, solids, physics, regressions, CLI, doc examples)"
cargo test --workspace

step "core builds for wasm32"
cargo build -p splitter --release --target wasm32-unknown-unknown

step "determinism goldens in WebAssembly (wasm32-wasip1 under Node's WASI)"
CARGO_TARGET_WASM32_WASIP1_RUNNER="node --no-warnings $PWD/scripts/wasi-run.mjs" \
    cargo test -p splitter --target wasm32-wasip1 --test goldens --test shape_goldens

step "glTF export passes the Khronos glTF-Validator"
mkdir -p target/gltf
cargo run --release -q -p splitter-cli -- break --seed 3 -o target/gltf/intact.glb --velocity 5
cargo run --release -q -p splitter-cli -- break --seed 7 -o target/gltf/web.glb --velocity 25
cargo run --release -q -p splitter-cli -- break --seed 11 -o target/gltf/fine.glb --velocity 40 \
    --at 0.2,1.2
cargo run --release -q -p splitter-cli -- break --seed 12 -o target/gltf/repeated.glb \
    --strike 0.7,0.7,30 --strike 0.3,1.1,8 --strike 0.7,0.7,10
cargo run --release -q -p splitter-cli -- break --seed 13 -o target/gltf/laminated.glb \
    --glass laminated --velocity 35
cargo run --release -q -p splitter-cli -- break --seed 14 -o target/gltf/tempered.glb \
    --glass tempered --velocity 100
cargo run --release -q -p splitter-cli -- simulate --seed 2 --velocity 25 --seconds 4 \
    -o target/gltf/fall.glb
cargo run --release -q -p splitter-cli -- simulate --seed 6 --strike 0.7,0.7,35 \
    --strike 0.3,1.1,12 --shard-contacts --convex-parts --seconds 2 -o target/gltf/fall-contacts.glb
node scripts/validate-gltf.mjs target/gltf/*.glb

step "animated fall plays in three.js (GLTFLoader, AnimationMixer: one clip, a track per falling shard, the simulator's final poses)"
node scripts/check-fall-gltf.mjs target/gltf/fall.glb target/gltf/fall-contacts.glb

step "wasm API module for the Node tests (wasm-bindgen, wasm-opt → target/wasm-api)"
bash scripts/build-wasm.sh

step "npm package splitter-glass (make npm): the tarball installed into a fresh project (Node ESM, tsc --strict, goldens, the CLI's JSON bytes, errors, memory, convex parts; splitter-glass/three in Node: poses, hits, meshes, events, tsc --strict; splitter-glass/rapier with the real rapier.js: falls, mass properties, pushes, errors)"
bash scripts/npm.sh
node --test packages/splitter-glass/tests/

step "wasm API under Node (raw module; and the package's room world = the raw World, bit for bit)"
node --test web/tests-node/

step "examples/three-minimal in Chromium (the tarball as a user installs it, vite, a click breaks the rotated pane where clicked, the shards rest on the floor through rapier.js)"
node --test examples/three-minimal/test.mjs

step "web app builds on the npm package (splitter-glass, splitter-glass/physics) and passes its browser tests (Chromium headless, software WebGL)"
(cd web && npm test)

step "benchmarks compile"
cargo bench --workspace --no-run

step "the CLI's main jobs run"
cargo run --release -q -p splitter-cli -- gallery -o target/gallery.png
cargo run --release -q -p splitter-cli -- bench --strikes 20 --velocity 40
cargo run --release -q -p splitter-cli -- bench --strikes 5 --velocity 100 --glass tempered

step "Python package: the wheel, a fresh-venv install, pytest (CLI equality, errors, GIL, batches, Ray datasets)"
bash scripts/python.sh
