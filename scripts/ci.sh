#!/usr/bin/env bash
# Everything CI checks, in order. `make test` runs this; so does `.ci/run`.
# Installs what it needs (rustup components and the wasm target) first.
set -euo pipefail
cd "$(dirname "$0")/.."

step() { printf '\n==> %s\n' "$*"; }

step "toolchain"
rustup component add rustfmt clippy >/dev/null
rustup target add wasm32-unknown-unknown wasm32-wasip1 >/dev/null
cargo --version

step "format"
cargo fmt --all -- --check

step "lint"
cargo clippy --workspace --all-targets -- -D warnings

step "docs"
RUSTDOCFLAGS="-D warnings" cargo doc --workspace --no-deps

step "tests (unit, property, statistics, goldens, regressions, CLI, doc examples)"
cargo test --workspace

step "core builds for wasm32"
cargo build -p splitter --release --target wasm32-unknown-unknown

step "determinism goldens in WebAssembly (wasm32-wasip1 under Node's WASI)"
CARGO_TARGET_WASM32_WASIP1_RUNNER="node --no-warnings $PWD/scripts/wasi-run.mjs" \
    cargo test -p splitter --target wasm32-wasip1 --test goldens

step "benchmarks compile"
cargo bench --workspace --no-run

step "the main job runs"
cargo run --release -q -p splitter-cli -- gallery -o target/gallery.png
cargo run --release -q -p splitter-cli -- bench --strikes 20 --velocity 40
