#!/usr/bin/env bash
# `pip install --no-build-isolation .` as a Python user does it (docs/install.md): a virtual
# environment made by Debian's python3 with --system-site-packages (NumPy, h5py, pytest and
# scikit-build from Debian), the package built and installed into it, then the Python tests run
# against the installed package from a folder outside the source and build trees.
# Usage: scripts/check_pip_install.sh [LOCOID_EXE]  (the command the tests compare the package with;
# default build/cli/locoid). Takes a full compile of the libraries (no ccache unless
# CMAKE_CXX_COMPILER_LAUNCHER is set in the environment).
set -euo pipefail
cd "$(dirname "$0")/.."
repo="$(pwd)"
exe="$(realpath "${1:-build/cli/locoid}")"
work="$(mktemp -d "${TMPDIR:-/tmp}/locoid-pip.XXXXXX")"
trap 'rm -rf "$work"' EXIT
/usr/bin/python3 -m venv --system-site-packages "$work/venv"
rm -rf _skbuild  # scikit-build's tree of an earlier run, configured for another interpreter
"$work/venv/bin/pip" install --no-build-isolation --no-index "$repo"
rm -rf _skbuild
cd "$work"
"$work/venv/bin/python" - <<PY
import locoid
assert locoid.__file__.startswith("$work/venv/"), locoid.__file__
print("installed:", locoid.__file__)
PY
LOCOID_EXE="$exe" OPENBLAS_NUM_THREADS=1 "$work/venv/bin/python" -m pytest -q -p no:cacheprovider \
  "$repo/tests/python"
