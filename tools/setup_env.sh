#!/usr/bin/env bash
# Create or refresh glpose's environment in this checkout, the one setup that `make install`
# (and so `make demo` / `make test`) and .ci/run use:
#   1. Mesa's EGL (headless OpenGL through llvmpipe, for the GL code and tests): installed with
#      apt-get (through sudo when not root) only when `ldconfig -p` lists no libEGL_mesa and
#      apt-get exists; elsewhere a note says what to install.
#   2. A virtual environment (default .venv, or $VENV) made with $PYTHON (default python3,
#      3.11 or newer) if it is missing, then `pip install ".[test]"` into it: glpose from this
#      checkout (not editable) with its test tools.
# Usage: tools/setup_env.sh            (from any folder; it works in the repository root)
set -euo pipefail
cd "$(dirname "$0")/.."
PYTHON="${PYTHON:-python3}"
VENV="${VENV:-.venv}"

say() { echo "setup_env: $*" >&2; }

# apt-get install PACKAGES..., as root or through sudo; `apt-get update` once first.
APT_UPDATED=""
apt_install() {
    local sudo=""
    if [ "$(id -u)" -ne 0 ]; then
        if ! command -v sudo >/dev/null; then
            say "not root and no sudo: install $* yourself (apt-get install $*)"
            return 0
        fi
        sudo="sudo"
    fi
    if [ -z "$APT_UPDATED" ]; then
        $sudo apt-get update -qq
        APT_UPDATED=1
    fi
    # env: sudo resets the environment, so pass DEBIAN_FRONTEND through it explicitly
    $sudo env DEBIAN_FRONTEND=noninteractive apt-get install -y -qq "$@"
}

# 1. Headless OpenGL: Mesa's EGL.
LDCONFIG="$(command -v ldconfig || echo /sbin/ldconfig)"  # /sbin is not on every user's PATH
# grep -c reads all of ldconfig's output: grep -q would stop early, and under pipefail the
# SIGPIPE that ldconfig then gets would read as "not found"
if ! "$LDCONFIG" -p 2>/dev/null | grep -c 'libEGL_mesa\.so' >/dev/null; then
    if command -v apt-get >/dev/null; then
        say "installing Mesa's EGL (libegl1 libegl-mesa0 libgl1-mesa-dri) with apt-get"
        apt_install libegl1 libegl-mesa0 libgl1-mesa-dri
    else
        say "Mesa's EGL (libEGL_mesa) not found and no apt-get here: install Mesa's EGL" \
            "with your package manager, or the GL commands and tests cannot run"
    fi
fi

# 2. The virtual environment.
if ! command -v "$PYTHON" >/dev/null; then
    say "$PYTHON not found: glpose needs Python 3.11 or newer (set PYTHON=/path/to/python3)"
    exit 1
fi
if ! "$PYTHON" -c 'import sys; sys.exit(sys.version_info < (3, 11))'; then
    say "$("$PYTHON" --version 2>&1) is too old: glpose needs Python 3.11 or newer" \
        "(set PYTHON=/path/to/python3.11)"
    exit 1
fi
if [ ! -x "$VENV/bin/python" ]; then
    if ! "$PYTHON" -c 'import ensurepip' 2>/dev/null && command -v apt-get >/dev/null; then
        # Debian/Ubuntu's python3 ships venv's pip bootstrap separately
        say "installing python3-venv with apt-get (python3 -m venv needs it)"
        apt_install python3-venv
    fi
    say "creating $VENV with $("$PYTHON" --version 2>&1)"
    rm -rf "$VENV"  # a half-made one from an interrupted run
    "$PYTHON" -m venv "$VENV"
fi
say "installing glpose and its test tools into $VENV"
"$VENV/bin/python" -m pip install --disable-pip-version-check ".[test]"
