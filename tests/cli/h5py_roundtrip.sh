#!/usr/bin/env bash
# A dataset written by h5py following DESIGN.md section 4 (row-major (N, m) and (N, p) arrays,
# experiments 000, 001, ... of unequal length, a /truth) is identified by `locoid identify`, and
# h5py reads the model file back: shapes, attributes, and the true poles recovered.
source "$(dirname "$0")/lib.sh" "$1"

"$PY" - <<'PY'
import h5py, numpy as np
rng = np.random.default_rng(7)
# A 3-state system with known poles 0.9, 0.5 +- 0.3j; 2 inputs, 2 outputs.
A = np.array([[0.9, 0.0, 0.0], [0.0, 0.5, 0.3], [0.0, -0.3, 0.5]])
B = rng.standard_normal((3, 2))
C = rng.standard_normal((2, 3))
D = rng.standard_normal((2, 2))
with h5py.File("dataset.h5", "w") as f:
    f.attrs["format"] = "locoid-dataset"
    f.attrs["version"] = 1
    f.attrs["dt"] = 0.01
    for j, N in enumerate([300, 420, 510]):
        u = rng.standard_normal((N, 2))
        x = rng.standard_normal(3)
        g = f.create_group(f"experiments/{j:03d}")
        g["x0"] = x
        y = np.empty((N, 2))
        for t in range(N):
            y[t] = C @ x + D @ u[t]
            x = A @ x + B @ u[t]
        g["u"] = u
        g["y"] = y
    t = f.create_group("truth")
    for name, M in dict(A=A, B=B, C=C, D=D).items():
        t[name] = M
PY

"$LOCOID" identify dataset.h5 --order 3 -o model.h5
"$LOCOID" score dataset.h5 model.h5 >score.json

"$PY" - <<'PY'
import h5py, json, numpy as np
with h5py.File("model.h5", "r") as f:
    assert f.attrs["format"] == "locoid-model"
    assert int(f.attrs["version"]) == 1
    assert f.attrs["implementation"] == "reference"
    m = f["model"]
    A, B, C, D = (np.asarray(m[k]) for k in "ABCD")
    assert A.shape == (3, 3) and B.shape == (3, 2) and C.shape == (2, 3) and D.shape == (2, 2)
    assert sorted(m["x0"].keys()) == ["000", "001", "002"]
    assert m["x0/000"].shape == (3,)
    assert m["singular_values"].ndim == 1
    assert m.attrs["order"] == 3
poles = np.sort_complex(np.linalg.eigvals(A))
true = np.sort_complex(np.array([0.5 - 0.3j, 0.5 + 0.3j, 0.9]))
assert np.max(np.abs(poles - true)) < 1e-8, poles
s = json.load(open("score.json"))
assert s["markov_rel_error"] < 1e-9, s
print("poles", poles, "markov_rel_error", s["markov_rel_error"])
PY
finish
