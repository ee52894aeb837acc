#!/usr/bin/env bash
# Chunked reading end to end (docs/scale.md): the same samples stored contiguous and HDF5-chunked
# with gzip (written by h5py) identify to the same model with any --chunk-samples and score the
# same with any --chunk-samples, `synth lti` writes chunked files (gzip-compressed with --gzip, to
# the same samples and model), and a bad chunk length or gzip level is one
# clear error.
source "$(dirname "$0")/lib.sh" "$1"

"$PY" - <<'PY'
import h5py, numpy as np
rng = np.random.default_rng(11)
A = np.diag([0.9, 0.6, -0.5])
B = rng.standard_normal((3, 2)); C = rng.standard_normal((3, 3)); D = rng.standard_normal((3, 2))
data = []
for N in [700, 950]:
    u = rng.standard_normal((N, 2)); x = rng.standard_normal(3); y = np.empty((N, 3))
    for t in range(N):
        y[t] = C @ x + D @ u[t]
        x = A @ x + B @ u[t]
    data.append((u, y + 0.05 * rng.standard_normal(y.shape)))
for name, opts in [("contiguous.h5", {}), ("chunked.h5", {"chunks": (50, 3), "compression": "gzip"})]:
    with h5py.File(name, "w") as f:
        f.attrs["format"] = "locoid-dataset"; f.attrs["version"] = 1
        for j, (u, y) in enumerate(data):
            g = f.create_group(f"experiments/{j:03d}")
            g.create_dataset("u", data=u, **({"chunks": (50, 2), "compression": "gzip"} if opts else {}))
            g.create_dataset("y", data=y, **opts)
PY

"$LOCOID" identify contiguous.h5 -o whole.h5 --order 3 --block-rows 6
"$LOCOID" identify chunked.h5 -o chunked37.h5 --order 3 --block-rows 6 --chunk-samples 37
"$LOCOID" identify contiguous.h5 -o stream37.h5 --order 3 --block-rows 6 --chunk-samples 37 \
    --rfactor stream
"$LOCOID" synth lti --states 2 --inputs 1 --outputs 2 --experiments 2 --samples 300 --seed 3 \
    -o synth.h5
"$LOCOID" synth lti --states 2 --inputs 1 --outputs 2 --experiments 2 --samples 300 --seed 3 \
    --gzip 6 -o synth_gzip.h5
"$LOCOID" identify synth.h5 -o synth_model.h5 --order 2
"$LOCOID" identify synth_gzip.h5 -o synth_gzip_model.h5 --order 2 --chunk-samples 37

"$PY" - <<'PY'
import h5py, numpy as np
def markov(path, count=15):
    with h5py.File(path) as f:
        A, B, C, D = (f["model/" + k][()] for k in "ABCD")
    out, P = [D], np.eye(A.shape[0])
    for _ in range(count):
        out.append(C @ P @ B); P = A @ P
    return np.vstack(out)
whole = markov("whole.h5")
for other in ["chunked37.h5", "stream37.h5"]:
    d = np.linalg.norm(markov(other) - whole) / np.linalg.norm(whole)
    assert d < 1e-10, (other, d)
    print(other, "relative Markov difference", d)
with h5py.File("synth.h5") as f:
    for name in ["u", "y"]:
        assert f["experiments/000/" + name].chunks is not None, name
    print("synth lti chunks", f["experiments/000/y"].chunks)
# --gzip: the same samples, compressed; identified (in chunks of 37) to the same model.
with h5py.File("synth.h5") as plain, h5py.File("synth_gzip.h5") as packed:
    for j in ["000", "001"]:
        for name in ["u", "y"]:
            d = packed[f"experiments/{j}/{name}"]
            assert d.compression == "gzip" and d.compression_opts == 6, (j, name, d.compression)
            assert plain[f"experiments/{j}/{name}"].compression is None, (j, name)
            assert np.array_equal(d[()], plain[f"experiments/{j}/{name}"][()]), (j, name)
d = np.linalg.norm(markov("synth_gzip_model.h5") - markov("synth_model.h5"))
assert d < 1e-10 * np.linalg.norm(markov("synth_model.h5")), d
print("synth lti --gzip 6: same samples, same model", d)
PY

"$LOCOID" score contiguous.h5 whole.h5 >score_whole.json
"$LOCOID" score chunked.h5 whole.h5 --chunk-samples 37 >score37.json
"$PY" - <<'PY'
import json
a, b = (json.load(open(f)) for f in ["score_whole.json", "score37.json"])
for key in ["fit_percent", "vaf_percent"]:
    for x, y in zip(a[key], b[key]):
        assert abs(x - y) <= 1e-12 * abs(x), (key, x, y)
print("score: the same fit with --chunk-samples 37", a["fit_percent_mean"])
PY

expect_error 1 bad.h5 -- identify contiguous.h5 -o bad.h5 --chunk-samples 0
expect_error 1 "" -- score contiguous.h5 whole.h5 --chunk-samples 0
expect_error 1 bad.h5 -- synth lti --samples 100 --gzip 10 -o bad.h5
finish
