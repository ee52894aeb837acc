#!/usr/bin/env bash
# `locoid synth walk`: the BVH it writes parses back (locoid bvh info / convert), its ground-truth
# sidecar matches it, random trials go into a directory, and bad inputs fail with one line and
# leave no output behind.
source "$(dirname "$0")/lib.sh" "$1"

"$LOCOID" synth walk -o walk.bvh
[[ -s walk.bvh && -s walk.truth.json ]] || fail "synth walk wrote no walk.bvh / walk.truth.json"
"$LOCOID" bvh info walk.bvh >info.txt || fail "bvh info cannot read the written BVH"
grep -q '^joints: 23 (72 channels)' info.txt || fail "expected 23 joints: $(head -3 info.txt)"
"$LOCOID" bvh convert walk.bvh --fps 30 -o walk30.bvh || fail "bvh convert cannot resample it"

"$PY" - <<'PY' || fail "the sidecar does not match the BVH"
import json, math
truth = json.load(open("walk.truth.json"))
frames = int(next(l for l in open("walk.bvh") if l.startswith("Frames:")).split()[1])
assert truth["format"] == "locoid-walk-truth" and truth["version"] == 1
assert truth["frames"] == frames, (truth["frames"], frames)
for key in ("phase_rad", "root_path_m", "root_height_m", "root_heading_deg"):
    assert len(truth[key]) == frames, key
assert len(truth["contact"]["right"]) == frames and len(truth["contact"]["left"]) == frames
assert all(b > a for a, b in zip(truth["phase_rad"], truth["phase_rad"][1:]))
# The default path: 5 m straight, then a 90 degree left arc of radius 2: it ends at (7, 2).
x, y = truth["root_path_m"][-1]
assert math.hypot(x - 7, y - 2) < 0.2, (x, y)
assert truth["params"]["path"]["segments"][1]["arc"]["angle_deg"] == 90
print("sidecar ok:", frames, "frames, ends at", round(x, 3), round(y, 3))
PY

cat >s_path.json <<'JSON'
{"start": {"position": [1, 1], "heading_deg": 45},
 "segments": [{"line": {"length": 2}}, {"bezier": {"controls": [[1, 0], [2, 1], [3, 1]]}}]}
JSON
"$LOCOID" synth walk --path s_path.json --speed 1.1 --step-length 0.65 --fps 50 --noise 1 --seed 3 \
  -o s.bvh
grep -Eq '^Frame Time:[[:space:]]+0.02$' s.bvh || fail "--fps 50 should give Frame Time 0.02: $(grep 'Frame Time' s.bvh)"

"$LOCOID" synth walk --trials 2 --seed 5 -o trials
for f in trials/walk_000.bvh trials/walk_001.bvh trials/walk_000.truth.json trials/walk_001.truth.json; do
  [[ -s $f ]] || fail "--trials 2 did not write $f"
done
"$LOCOID" bvh info trials/walk_001.bvh >/dev/null || fail "random trial does not parse back"

echo '{"segments": [{"arc": {"radius": -2, "angle_deg": 90}}]}' >bad_radius.json
echo '{"segments": [{"line": {"lenght": 2}}]}' >misspelt.json
echo '{"segments": [' >truncated.json
expect_error 1 out.bvh -- synth walk --path bad_radius.json -o out.bvh
grep -q 'segments\[0\].arc.radius' stderr.txt || fail "the message should name segments[0].arc.radius"
expect_error 1 out.bvh -- synth walk --path misspelt.json -o out.bvh
expect_error 1 out.bvh -- synth walk --path truncated.json -o out.bvh
expect_error 1 out.bvh -- synth walk --path missing.json -o out.bvh
expect_error 1 out.bvh -- synth walk --speed 0 -o out.bvh
expect_error 1 out.bvh -- synth walk --fps 0 -o out.bvh
expect_error 1 out.bvh -- synth walk --trials 2 --path s_path.json -o out.bvh
expect_error 2 out.bvh -- synth walk --speed fast -o out.bvh
[[ -e out.truth.json ]] && fail "a failed synth walk left out.truth.json behind"
finish
