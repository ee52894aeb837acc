#!/usr/bin/env bash
# The acceptance line of issue 2: synth -> identify -> score on the paper-sized noise-free problem
# must recover the Markov parameters to 1e-10.
source "$(dirname "$0")/lib.sh" "$1"

"$LOCOID" synth lti --states 10 --inputs 3 --outputs 24 --experiments 10 --samples 1000 --seed 1 -o d.h5 &&
  "$LOCOID" identify d.h5 --order 10 --block-rows 20 -o m.h5 &&
  "$LOCOID" score d.h5 m.h5 >score.json

"$PY" - score.json <<'PY'
import json, sys
s = json.load(open(sys.argv[1]))
for key in ["markov_rel_error", "hinf_rel_error", "eig_match_error", "max_principal_angle_deg",
            "spectral_radius", "fit_percent_mean", "fit_percent_min", "vaf_percent_mean"]:
    assert key in s, f"missing key {key}"
assert s["markov_rel_error"] < 1e-10, f"markov_rel_error = {s['markov_rel_error']}"
assert s["fit_percent_min"] > 99.999, f"fit_percent_min = {s['fit_percent_min']}"
assert s["order"] == 10 and s["experiments"] == 10
print("markov_rel_error", s["markov_rel_error"], "fit_percent_min", s["fit_percent_min"])
PY

# The model file carries the run's report.
"$PY" - m.h5 <<'PY'
import h5py, sys
with h5py.File(sys.argv[1], "r") as f:
    assert f.attrs["format"] == "locoid-model", f.attrs["format"]
    m = f["model"]
    for key in ["order", "block_rows", "status", "message", "condition_ac", "condition_bd",
                "condition_x0", "seconds_total", "rfactor"]:
        assert key in m.attrs, f"missing attribute {key}"
    assert m.attrs["order"] == 10 and m.attrs["block_rows"] == 20
    assert m.attrs["status"] == "success", m.attrs["status"]
    assert len(m["x0"]) == 10 and m["singular_values"].shape[0] >= 10
PY

# Without a truth the truth-based scores are null, the fit is still computed.
"$PY" - d.h5 <<'PY'
import h5py, sys
with h5py.File(sys.argv[1], "a") as f:
    del f["truth"]
PY
"$LOCOID" score d.h5 m.h5 >score_no_truth.json
"$PY" - score_no_truth.json <<'PY'
import json, sys
s = json.load(open(sys.argv[1]))
assert s["markov_rel_error"] is None and s["max_principal_angle_deg"] is None, s
assert s["fit_percent_min"] > 99.999, s
PY
finish
