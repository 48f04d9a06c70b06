#!/usr/bin/env bash
# The Python package end to end (scripts/ci.sh runs it): a virtual
# environment with the build and test tools of python/requirements-dev.txt
# (maturin, numpy, pytest, pyarrow, ray, tqdm, mypy from PyPI), the wheel
# (scripts/wheel.sh), the wheel installed into it, the type checks (mypy
# --strict on the package; stubtest: the .pyi stubs match the built
# module) and the pytest suite (python/tests). Arguments go to pytest, e.g. `bash scripts/python.sh -k dataset`.
set -euo pipefail
cd "$(dirname "$0")/.."
source scripts/python-env.sh
python_env

bash scripts/wheel.sh
wheel=$(ls target/wheels/splitter_glass-*.whl)
"$PY" -m pip install -q --disable-pip-version-check --force-reinstall --no-deps "$wheel"
"$PY" -m mypy --config-file python/pyproject.toml python/splitter_glass
"$PY" -m mypy.stubtest --mypy-config-file python/pyproject.toml splitter_glass._native
SPLITTER_WHEEL="$PWD/$wheel" "$PY" -m pytest python/tests "$@"
