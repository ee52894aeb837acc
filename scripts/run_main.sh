#!/usr/bin/env bash
# The main job on a fresh Debian 12 machine: install the packages, build, and run the validation
# suite on its embedded defaults (reference and SLICOT; real data from the first folder of
# docs/data.md's search order, e.g. what scripts/fetch_data.sh fetched; without it the real-data
# cases are skipped with a note saying how to fetch them) against the committed baseline. Results: reports/out/results.json and the report
# reports/out/index.html. Extra arguments go to `locoid suite` (e.g. --quick, --impl NAME=CMD).
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/bootstrap.sh
# The matrices are small: BLAS threads only contend for the cores (10x slower on a busy machine).
export OPENBLAS_NUM_THREADS="${OPENBLAS_NUM_THREADS:-1}"
scripts/build.sh build
exec build/cli/locoid suite -o reports/out --baseline reports/baseline/full.json "$@"
