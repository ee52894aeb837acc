#!/usr/bin/env bash
# Every malformed input fails with exactly one stderr line, exit code 1 (2 for command lines that
# CLI11 cannot parse), no signal, and no output file left behind.
source "$(dirname "$0")/lib.sh" "$1"

"$LOCOID" synth lti --states 3 --inputs 2 --outputs 2 --experiments 3 --samples 200 --seed 4 -o good.h5
"$LOCOID" synth lti --states 3 --inputs 2 --outputs 2 --experiments 2 --samples 200 --seed 5 -o other.h5
"$LOCOID" identify good.h5 --order 3 -o good_model.h5
"$LOCOID" synth lti --states 4 --inputs 1 --outputs 1 --experiments 2 --samples 10 --seed 6 -o short.h5
echo "this is not an HDF5 file" >not_hdf5.h5
: >empty.h5

# Datasets that break DESIGN.md section 4 in one way each, written with h5py.
"$PY" - <<'PY'
import h5py, numpy as np
rng = np.random.default_rng(0)
def dataset(name, u, y, fmt="locoid-dataset", version=1):
    with h5py.File(name, "w") as f:
        f.attrs["format"] = fmt
        f.attrs["version"] = version
        for j in range(3):
            g = f.create_group(f"experiments/{j:03d}")
            g["u"] = u(j)
            g["y"] = y(j)
u = lambda j: rng.standard_normal((300, 2))
y = lambda j: rng.standard_normal((300, 2))
def y_nan(j):
    v = rng.standard_normal((300, 2))
    if j == 1:
        v[17, 1] = np.nan
    return v
def y_inf(j):
    v = rng.standard_normal((300, 2))
    v[3, 0] = np.inf
    return v
dataset("nan.h5", u, y_nan)
dataset("inf.h5", u, y_inf)
dataset("wrong_format.h5", u, y, fmt="something-else")
dataset("wrong_version.h5", u, y, version=99)
dataset("mismatched_n.h5", u, lambda j: rng.standard_normal((299, 2)))
dataset("mismatched_p.h5", u, lambda j: rng.standard_normal((300, 1 + j)))
dataset("int_data.h5", u, lambda j: np.ones((300, 2), dtype=np.int32))
with h5py.File("no_experiments.h5", "w") as f:
    f.attrs["format"] = "locoid-dataset"
    f.attrs["version"] = 1
with h5py.File("no_y.h5", "w") as f:
    f.attrs["format"] = "locoid-dataset"
    f.attrs["version"] = 1
    f.create_group("experiments/000")["u"] = rng.standard_normal((300, 2))
PY

# identify: bad files
expect_error 1 m.h5 -- identify missing.h5 -o m.h5
expect_error 1 m.h5 -- identify not_hdf5.h5 -o m.h5
expect_error 1 m.h5 -- identify empty.h5 -o m.h5
for bad in nan inf wrong_format wrong_version mismatched_n mismatched_p int_data no_experiments no_y; do
  expect_error 1 m.h5 -- identify "$bad.h5" --order 2 -o m.h5
done
expect_error 1 m.h5 -- identify good_model.h5 -o m.h5  # a model file is not a dataset
# identify: bad option values and impossible requests
expect_error 1 m.h5 -- identify good.h5 --order abc -o m.h5
expect_error 1 m.h5 -- identify good.h5 --order 0 -o m.h5
expect_error 1 m.h5 -- identify good.h5 --order -2 -o m.h5
expect_error 1 m.h5 -- identify good.h5 --order 3.5 -o m.h5
expect_error 1 m.h5 -- identify good.h5 --order 10 --block-rows 10 -o m.h5
expect_error 1 m.h5 -- identify good.h5 --order 10 --block-rows 5 -o m.h5
expect_error 1 m.h5 -- identify good.h5 --block-rows 0 -o m.h5
# s = 1 with the validation rule once ended in a segmentation fault (issue 28).
for rule in noise-floor largest-gap validation; do
  expect_error 1 m.h5 -- identify good.h5 --order-rule "$rule" --block-rows 1 -o m.h5
done
expect_error 1 m.h5 -- identify good.h5 --order 3 --block-rows 200 -o m.h5  # N_j < 2s
expect_error 1 m.h5 -- identify short.h5 --order 4 -o m.h5
expect_error 1 m.h5 -- identify good.h5 --bd eq12 -o m.h5
expect_error 1 m.h5 -- identify good.h5 --x0 eq17 -o m.h5
expect_error 1 m.h5 -- identify good.h5 --rfactor svd -o m.h5
expect_error 1 m.h5 -- identify good.h5 --stability lyapunov -o m.h5
expect_error 1 m.h5 -- identify good.h5 --stability-margin 1.5 -o m.h5
expect_error 1 m.h5 -- identify good.h5 --order-rule gap -o m.h5
expect_error 1 "" -- identify good.h5 --order 3 -o no_such_dir/m.h5
# identify: command lines CLI11 rejects
expect_error 2 "" -- identify good.h5
expect_error 2 m.h5 -- identify good.h5 --no-such-flag -o m.h5
expect_error 2 "" -- no-such-command

# synth: bad option values
expect_error 1 d.h5 -- synth lti --states 0 --inputs 1 --outputs 1 --experiments 1 --samples 100 -o d.h5
expect_error 1 d.h5 -- synth lti --states 2 --inputs 1 --outputs 0 --experiments 1 --samples 100 -o d.h5
expect_error 1 d.h5 -- synth lti --states 2 --inputs 1 --outputs 1 --experiments 0 --samples 100 -o d.h5
expect_error 1 d.h5 -- synth lti --states 2 --inputs 1 --outputs 1 --experiments 1 --samples 100 --samples-max 50 -o d.h5
expect_error 1 d.h5 -- synth lti --states 2 --inputs 1 --outputs 1 --experiments 1 --samples 100 --pole-radius -1 -o d.h5
expect_error 1 d.h5 -- synth lti --states 2 --inputs 1 --outputs 1 --experiments 1 --samples 100 --snr nan -o d.h5
expect_error 1 d.h5 -- synth lti --states 2 --inputs 1 --outputs 1 --experiments 1 --samples 100 --input pink -o d.h5
# one experiment larger than the memory: refused up front (1e11 samples x 3 doubles = 2.4 TB)
expect_error 1 d.h5 -- synth lti --states 2 --inputs 1 --outputs 1 --experiments 1 --samples 100000000000 -o d.h5
expect_error 2 d.h5 -- synth lti --states two --inputs 1 --outputs 1 --experiments 1 --samples 100 -o d.h5
expect_error 2 d.h5 -- synth lti --states 2 --inputs 1 --outputs 1 --experiments 1 -o d.h5

# score: bad files and mismatches
expect_error 1 "" -- score missing.h5 good_model.h5
expect_error 1 "" -- score good.h5 missing.h5
expect_error 1 "" -- score good.h5 not_hdf5.h5
expect_error 1 "" -- score good.h5 good.h5         # a dataset is not a model file
expect_error 1 "" -- score other.h5 good_model.h5  # 2 experiments, the model has 3 x0
expect_error 1 "" -- score nan.h5 good_model.h5

# A status other than success: the model is written, with one warning line and exit code 0.
"$PY" - <<'PY'
import h5py, numpy as np
rng = np.random.default_rng(1)
with h5py.File("constant_input.h5", "w") as f:
    f.attrs["format"] = "locoid-dataset"
    f.attrs["version"] = 1
    for j in range(3):
        g = f.create_group(f"experiments/{j:03d}")
        g["u"] = np.ones((300, 1))
        g["y"] = rng.standard_normal((300, 2))
PY
rc=0
"$LOCOID" identify constant_input.h5 --order 2 -o warned.h5 2>stderr.txt || rc=$?
if [[ $rc -ne 0 || $(wc -l <stderr.txt) -ne 1 ]] || ! grep -q '^locoid: warning: ' stderr.txt ||
  [[ ! -f warned.h5 ]]; then
  fail "constant input: expected exit 0, one warning line and a model; got $rc: $(cat stderr.txt)"
else
  echo "ok (0): warning -> $(cat stderr.txt)"
fi

# suite
expect_error 1 suite_out -- suite --cases 'no-such-case*' -o suite_out
finish
