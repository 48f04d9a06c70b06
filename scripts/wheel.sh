#!/usr/bin/env bash
# Builds the Python wheel `splitter-glass` (abi3, CPython >= 3.9) into
# target/wheels with maturin (`make wheel`). Installs maturin into
# target/venv first when it is missing.
set -euo pipefail
cd "$(dirname "$0")/.."
source scripts/python-env.sh
python_env maturin

rm -f target/wheels/splitter_glass-*.whl
"$(dirname "$PY")/maturin" build --release --quiet -m python/Cargo.toml -i "$PY" --out target/wheels
ls -l target/wheels/splitter_glass-*.whl
