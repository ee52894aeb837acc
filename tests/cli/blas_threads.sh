#!/usr/bin/env bash
# locoid runs the BLAS on one thread unless the user chose a count (reference/ident/blas_threads.hpp):
# the model file's blas_threads attribute says what identify ran with.
source "$(dirname "$0")/lib.sh" "$1"
# OpenBLAS's own default is one thread a core and it caps a request at the cores: on one core
# neither case can be told apart.
if [[ $(nproc) -lt 2 ]]; then
  echo "SKIP: needs 2 cores (has $(nproc))"
  exit 77
fi

"$LOCOID" synth lti --states 2 --inputs 1 --outputs 2 --experiments 2 --samples 300 --seed 3 \
    -o data.h5
env -u OPENBLAS_NUM_THREADS -u GOTO_NUM_THREADS -u OMP_NUM_THREADS \
    "$LOCOID" identify data.h5 -o unset.h5 --order 2
OPENBLAS_NUM_THREADS=2 "$LOCOID" identify data.h5 -o two.h5 --order 2

"$PY" - <<'PY'
import h5py, sys
got = {name: int(h5py.File(name)["model"].attrs["blas_threads"]) for name in ["unset.h5", "two.h5"]}
# unset: locoid's default of one thread; OPENBLAS_NUM_THREADS=2: the user's choice stands.
if got != {"unset.h5": 1, "two.h5": 2}:
    sys.exit(f"blas_threads: expected unset.h5 1 and two.h5 2, got {got}")
PY
finish
