# locoid learn / walk / eval end to end on procedural trials (locoid synth walk), and their
# errors on bad input: one line `locoid: error: ...`, the documented exit code, no output left.
source "$(dirname "$0")/lib.sh" "$1"

"$LOCOID" synth walk --trials 7 --fps 30 --seed 4 -o trials 2>/dev/null
"$LOCOID" learn trials/walk_00[0-5].bvh -o walk.h5 2>learn.txt || fail "learn: $(cat learn.txt)"
[[ -f walk.h5 ]] || fail "learn wrote no walk.h5"
$PY - <<'PY' || fail "walk.h5 does not have the documented layout"
import h5py
f = h5py.File("walk.h5", "r")
assert f.attrs["format"] == "locoid-locomotion-model" and f.attrs["version"] == 1
for g in ["preprocessing", "ps", "s1", "s2", "s3", "s4", "s5"]:
    assert f[g]["A"].shape[0] == f[g]["A"].shape[1]
    assert f[g]["operating_point"]["y_mean"].shape == (f[g]["C"].shape[0],)
assert f["ps"]["B"].shape[1] == 4 and f["preprocessing"]["B"].shape[1] == 0
assert len(f["training"]) == 6 and len(f["skeleton"]["joints"]) == 23
PY

cat >path.json <<'JSON'
{"segments": [{"line": {"length": 5.0}}, {"arc": {"radius": 2.0, "angle_deg": 90}}]}
JSON
"$LOCOID" walk walk.h5 --path path.json -o out.bvh 2>walk.txt || fail "walk --path: $(cat walk.txt)"
"$LOCOID" bvh info out.bvh >info.txt || fail "out.bvh does not parse back"
grep -q '^frames: ' info.txt || fail "bvh info of out.bvh: $(cat info.txt)"
"$LOCOID" walk walk.h5 --pelvis-from trials/walk_006.bvh -o pelvis.bvh 2>/dev/null ||
  fail "walk --pelvis-from failed"
"$LOCOID" walk walk.h5 --path path.json --start-pose trials/walk_006.bvh --fps 60 -o start.bvh \
  2>/dev/null || fail "walk --start-pose --fps failed"

"$LOCOID" eval walk.h5 trials/walk_006.bvh >eval.json || fail "eval failed"
$PY - <<'PY' || fail "eval JSON: $(head -c 400 eval.json)"
import json
r = json.load(open("eval.json"))
assert isinstance(r, dict) and r["capture"].endswith("walk_006.bvh")
for k in ["model", "baseline_mean_pose", "baseline_nearest_trial"]:
    a = r[k]["joint_angle_deg"]
    assert set(["mean", "rms", "p95", "max", "per_joint", "per_chain"]) <= set(a)
    assert r[k]["position_error_mm"] >= 0 and "left" in r[k]["footskate"]
# The procedural gait is recovered: well below the mean pose (measured 2-3 deg against 6).
assert r["model"]["joint_angle_deg"]["mean"] < 0.5 * r["baseline_mean_pose"]["joint_angle_deg"]["mean"]
assert "footskate" in r["captured"]
# Gait metrics per motion: the capture walks (feet still a quarter of the time), the mean-pose
# baseline is a frozen pose gliding along the path (no knee motion, feet never still).
for k in ["model", "model_foot_locked", "baseline_mean_pose", "baseline_nearest_trial", "captured"]:
    g = r[k]["gait"]
    assert {"stance_speed_median_cm_s", "still_fraction", "cadence_steps_min", "knee_range_deg",
            "step_speed_ratio", "right", "left"} <= set(g), k
c, frozen = r["captured"]["gait"], r["baseline_mean_pose"]["gait"]
assert c["still_fraction"] >= 0.25 and c["knee_range_deg"] > 30, c
assert frozen["knee_range_deg"] < 1 and frozen["still_fraction"] < 0.05, frozen
PY
"$LOCOID" eval walk.h5 trials/walk_005.bvh trials/walk_006.bvh >eval2.json || fail "eval of two"
$PY -c 'import json; r = json.load(open("eval2.json")); assert isinstance(r, list) and len(r) == 2' ||
  fail "eval of two captures is not a list of two"

# Bad inputs.
sed 's/left_knee/left_knee_renamed/' trials/walk_000.bvh >renamed.bvh
expect_error 1 bad.h5 -- learn trials/walk_000.bvh renamed.bvh -o bad.h5
expect_error 1 bad.h5 -- learn trials/walk_000.bvh missing.bvh -o bad.h5
expect_error 1 bad.h5 -- learn trials/walk_000.bvh --orders 10,10 -o bad.h5
expect_error 1 bad.h5 -- learn trials/walk_000.bvh --orders 10,x,15,15,10,10,10 -o bad.h5
expect_error 1 bad.h5 -- learn trials/walk_000.bvh --fps -3 -o bad.h5
expect_error 2 bad.h5 -- learn -o bad.h5
expect_error 1 bad.bvh -- walk walk.h5 -o bad.bvh
expect_error 1 bad.bvh -- walk walk.h5 --path path.json --pelvis-from trials/walk_006.bvh -o bad.bvh
echo '{"segments": [{"arc": {"radius": -2.0, "angle_deg": 90}}]}' >badpath.json
expect_error 1 bad.bvh -- walk walk.h5 --path badpath.json -o bad.bvh
expect_error 1 bad.bvh -- walk walk.h5 --path path.json --speed -1 -o bad.bvh
expect_error 1 bad.bvh -- walk path.json --path path.json -o bad.bvh
# --pelvis-from takes a capture of any skeleton (its joint names are not the model's business).
"$LOCOID" walk walk.h5 --pelvis-from renamed.bvh -o renamed_walk.bvh 2>/dev/null ||
  fail "walk --pelvis-from a capture of another skeleton failed"
expect_error 1 bad.bvh -- walk walk.h5 --pelvis-from missing.bvh -o bad.bvh
# --pelvis-window walks a part of the capture: 2 s at 30 fps are 61 frames (both ends kept).
"$LOCOID" walk walk.h5 --pelvis-from trials/walk_006.bvh --pelvis-window 1 3 -o part.bvh \
  2>part.txt || fail "walk --pelvis-window: $(cat part.txt)"
"$LOCOID" bvh info part.bvh | grep -q '^frames: 61$' ||
  fail "walk --pelvis-window 1 3: $("$LOCOID" bvh info part.bvh | grep frames)"
expect_error 1 bad.bvh -- walk walk.h5 --pelvis-from trials/walk_006.bvh --pelvis-window 3 1 -o bad.bvh
expect_error 1 bad.bvh -- walk walk.h5 --path path.json --pelvis-window 1 3 -o bad.bvh
expect_error 2 bad.bvh -- walk walk.h5 --pelvis-from trials/walk_006.bvh --pelvis-window 1 -o bad.bvh
# locoid view and walk --view: one page each, the renderer's data not left beside it.
"$LOCOID" walk walk.h5 --path path.json -o viewed.bvh --view viewed.html 2>view.txt ||
  fail "walk --view: $(cat view.txt)"
grep -q "beside 6 captures" view.txt || fail "walk --view: not beside the 6 training captures: $(cat view.txt)"
"$LOCOID" view out.bvh trials/walk_006.bvh renamed.bvh -o page.html 2>view.txt ||
  fail "view: $(cat view.txt)"
[[ -s page.html && -s viewed.html ]] || fail "view or walk --view wrote no page"
if ls -A | grep -q '\.view\.'; then fail "view left its data beside the page: $(ls -A | grep '\.view\.')"; fi
expect_error 1 bad.html -- view out.bvh missing.bvh -o bad.html
expect_error 1 bad.html -- view trials/walk_000.truth.json -o bad.html
expect_error 1 bad.txt -- view out.bvh -o bad.txt
expect_error 2 "" -- view out.bvh
expect_error 1 bad.bvh -- walk walk.h5 --path path.json -o bad.bvh --view bad.txt
expect_error 1 "" -- eval walk.h5 renamed.bvh
expect_error 1 "" -- eval missing.h5 trials/walk_006.bvh
expect_error 1 "" -- eval walk.h5 trials/walk_006.bvh --skate-speed 0
finish
