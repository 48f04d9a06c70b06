# Sourced by scripts/wheel.sh and scripts/python.sh: the Python virtual
# environment of the build (target/venv, or $SPLITTER_VENV), made when
# missing, with the packages of python/requirements-dev.txt whose names are
# given (all of them with no names), installed from PyPI at the pinned
# versions. Sets PY to its interpreter.
python_env() {
    local venv=${SPLITTER_VENV:-target/venv}
    if [ ! -x "$venv/bin/python" ]; then
        if ! python3 -m venv --help >/dev/null 2>&1; then
            if [ "$(id -u)" = 0 ]; then SUDO=""; else SUDO="sudo"; fi
            $SUDO apt-get update -qq
            DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq python3-venv >/dev/null
        fi
        python3 -m venv "$venv"
    fi
    PY="$venv/bin/python"
    local wanted
    if [ $# = 0 ]; then
        wanted=$(grep -v '^#' python/requirements-dev.txt)
    else
        wanted=$(for name in "$@"; do grep -i "^$name==" python/requirements-dev.txt; done)
    fi
    # Quick when everything is there already: pip checks and returns.
    # shellcheck disable=SC2086
    "$PY" -m pip install -q --disable-pip-version-check $wanted
}
