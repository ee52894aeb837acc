#!/usr/bin/env bash
# Builds and runs one of the reader fuzzers for $2 seconds (default 600): path_json or hdf5_files
# (the BVH one has its own script, run_bvh_fuzzer.sh, which also seeds from the captures).
# See fuzz/README.md.
set -euo pipefail
name=${1:?usage: fuzz/run_fuzzer.sh path_json|hdf5_files [SECONDS]}
seconds=${2:-600}
top=$(cd "$(dirname "$0")/.." && pwd)
build=${LOCOID_FUZZ_BUILD:-$top/build-fuzz}
cmake -S "$top" -B "$build" -G Ninja -DCMAKE_C_COMPILER=clang -DCMAKE_CXX_COMPILER=clang++ \
  -DCMAKE_BUILD_TYPE=RelWithDebInfo -DLOCOID_FUZZ=ON >/dev/null
cmake --build "$build" --target "${name}_fuzzer"
mkdir -p "$build/fuzz-corpus-$name" "$build/fuzz-artifacts-$name"
seeds=()
[ -d "$top/fuzz/corpus/$name" ] && seeds+=("$top/fuzz/corpus/$name")
"$build/fuzz/${name}_fuzzer" "$build/fuzz-corpus-$name" "${seeds[@]}" \
  -max_total_time="$seconds" -max_len=4096 -rss_limit_mb=2048 -timeout=10 \
  -artifact_prefix="$build/fuzz-artifacts-$name/" -print_final_stats=1
