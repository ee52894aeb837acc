#!/usr/bin/env bash
# Builds (if needed) and runs every test. Usage: scripts/test.sh [BUILD_DIR]
set -euo pipefail
cd "$(dirname "$0")/.."
build_dir="${1:-build}"
# Small matrices: BLAS threads only contend with ctest -j2 for the cores.
export OPENBLAS_NUM_THREADS="${OPENBLAS_NUM_THREADS:-1}"
scripts/build.sh "$build_dir"
ctest --test-dir "$build_dir" --output-on-failure -j "${JOBS:-2}"
