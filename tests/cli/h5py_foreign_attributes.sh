#!/usr/bin/env bash
# A dataset from another writer (h5py) with attributes of every kind numpy produces: arrays,
# numpy bool (h5py's enum), fixed- and variable-length strings, complex numbers, a compound
# record. Unknown attributes are ignored, so `locoid identify` reads the file; a numpy bool where
# locoid expects a flag reads as 0/1; a known attribute of the wrong type is still refused.
source "$(dirname "$0")/lib.sh" "$1"

if ! "$PY" -c "import h5py, numpy" 2>/dev/null; then
  echo "SKIP: h5py or numpy is not installed for $PY"
  exit 77
fi

"$PY" - <<'PY'
import h5py, numpy as np
rng = np.random.default_rng(3)
A = np.array([[0.8, 0.2], [-0.2, 0.8]])
B = rng.standard_normal((2, 1)); C = rng.standard_normal((1, 2)); D = np.zeros((1, 1))
def foreign(attrs):
    attrs["hankel_sv"] = np.array([3.0, 2.0, 1e-3])          # float array
    attrs["orders"] = np.arange(4, dtype=np.int32)           # integer array
    attrs["noisy"] = np.bool_(True)                          # h5py enum FALSE/TRUE
    attrs["fixed"] = np.bytes_(b"fixed-length")              # fixed-length string
    attrs["names"] = np.array([b"a", b"bc"], dtype="S2")     # array of fixed strings
    attrs["note"] = "variable-length UTF-8"                  # variable-length string
    attrs["pole"] = np.complex128(0.8 + 0.2j)                # complex (a compound of two floats)
    attrs["record"] = np.array((1, 2.5), dtype=[("a", "<i4"), ("b", "<f8")])[()]  # compound
with h5py.File("foreign.h5", "w") as f:
    f.attrs["format"] = "locoid-dataset"
    f.attrs["version"] = 1
    foreign(f.attrs)
    u = rng.standard_normal((400, 1)); x = np.zeros(2); y = np.empty((400, 1))
    for t in range(400):
        y[t] = C @ x + D @ u[t]; x = A @ x + B @ u[t]
    g = f.create_group("experiments/000")
    g["u"] = u; g["y"] = y
    foreign(g.attrs)
    t = f.create_group("truth")
    for name, M in dict(A=A, B=B, C=C, D=D).items():
        t[name] = M
    foreign(t.attrs)
with h5py.File("bad_version.h5", "w") as f:
    f.attrs["format"] = "locoid-dataset"
    f.attrs["version"] = np.array([1, 1])
    f.create_group("experiments/000")["u"] = np.zeros((10, 1))
    f["experiments/000/y"] = np.zeros((10, 1))
PY

"$LOCOID" identify foreign.h5 --order 2 -o model.h5 || fail "identify refused a file with foreign attributes"
[[ -f model.h5 ]] || fail "no model written for foreign.h5"
expect_error 1 model2.h5 -- identify bad_version.h5 --order 1 -o model2.h5
grep -q 'attribute "version" of /.*expected a scalar' stderr.txt ||
  fail "an array where the version is expected: $(cat stderr.txt)"

finish
