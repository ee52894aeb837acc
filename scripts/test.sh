#!/usr/bin/env bash
# Builds (if needed) and runs every test. Usage: scripts/test.sh [BUILD_DIR]
set -euo pipefail
cd "$(dirname "$0")/.."
build_dir="${1:-build}"
scripts/build.sh "$build_dir"
ctest --test-dir "$build_dir" --output-on-failure -j "${JOBS:-2}"
