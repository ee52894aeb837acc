#!/usr/bin/env bash
# Builds and runs the BVH fuzzer for $1 seconds (default 600). See fuzz/README.md.
set -euo pipefail
seconds=${1:-600}
top=$(cd "$(dirname "$0")/.." && pwd)
build=${LOCOID_FUZZ_BUILD:-$top/build-fuzz}
cmake -S "$top" -B "$build" -G Ninja -DCMAKE_C_COMPILER=clang -DCMAKE_CXX_COMPILER=clang++ \
  -DCMAKE_BUILD_TYPE=RelWithDebInfo -DLOCOID_FUZZ=ON >/dev/null
cmake --build "$build" --target bvh_fuzzer
mkdir -p "$build/fuzz-corpus" "$build/fuzz-artifacts"
seeds=("$top/fuzz/corpus/bvh")
data="$top/../shared/data/mocap"
if [ -d "$data" ]; then
  for d in "$data"/*/; do seeds+=("$d"); done
fi
"$build/fuzz/bvh_fuzzer" "$build/fuzz-corpus" "${seeds[@]}" \
  -max_total_time="$seconds" -max_len=8192 -rss_limit_mb=2048 -timeout=10 \
  -artifact_prefix="$build/fuzz-artifacts/" -print_final_stats=1
