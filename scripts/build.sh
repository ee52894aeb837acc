#!/usr/bin/env bash
# Configures (once) and builds locoid. Usage: scripts/build.sh [BUILD_DIR [extra cmake args...]]
# Default BUILD_DIR is build/ (Release). Uses -j2 unless JOBS is set.
set -euo pipefail
cd "$(dirname "$0")/.."
build_dir="${1:-build}"
shift || true
if [[ ! -f "$build_dir/build.ninja" || $# -gt 0 ]]; then
  cmake -S . -B "$build_dir" -G Ninja "$@"
fi
cmake --build "$build_dir" -j "${JOBS:-2}"
