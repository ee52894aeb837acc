#!/usr/bin/env bash
# `locoid suite` with foreign implementations that misbehave in one way each
# (tests/cli/impls/peer_impl.py): one sleeps far past the time limit on one run, one writes its
# own status into the model file, one fails every case. Checks the results.json fields that
# record it (docs/results_schema.md, version 3), --keep-failed, and the exit status with and
# without --judge and --baseline. The limit (20 s) is far above a Python start-up on a loaded
# machine and far below the slow run's hour, so no check races the clock.
IMPLS="$(cd "$(dirname "$0")/impls" && pwd)"
source "$(dirname "$0")/lib.sh" "$1"
peer() { echo "$PY $IMPLS/peer_impl.py $1 {dataset} {model} {order} {block_rows} ${2:-}"; }
CASES='multi-dataset/vs-concatenation'

# Without --impl the reference alone is judged; its run gives the concatenated record's length.
rc=0
"$LOCOID" suite --no-data --cases "$CASES" -o ref >ref.txt 2>ref.err || rc=$?
[[ $rc -eq 0 ]] || fail "reference-only run exited $rc: $(cat ref.err)"
grep -q 'for reference (judged): 1 passed, 0 failed, 0 not run' ref.txt || fail "summary: $(tail -2 ref.txt)"
N=$("$PY" - ref/results.json <<'PY'
import json, sys
r = json.load(open(sys.argv[1]))
assert r["summary"]["judged"] == ["reference"], r["summary"]
runs = {run["label"]: run for run in r["cases"][0]["implementations"][0]["runs"]}
print(runs["concatenated"]["samples"])
PY
)

# The three peers, judged by default: the slow and the failing one fail, so the exit status is 1.
rc=0
"$LOCOID" suite --no-data --cases "$CASES" --impl-timeout 20 --keep-failed kept \
  --impl slow="$(peer slow-on-samples "$N")" --impl status="$(peer own-status)" \
  --impl failing="$(peer fail-always)" -o three >three.txt 2>three.err || rc=$?
[[ $rc -eq 1 ]] || fail "three peers exited $rc, expected 1: $(cat three.err)"
grep -q 'cases failed for slow, status, failing (judged' three.err || fail "$(cat three.err)"
grep -q '^kept: failing, run .multi. of multi-dataset/vs-concatenation: .*; rerun: ' three.txt ||
  fail "no kept line for failing: $(cat three.txt)"
"$PY" - three/results.json "$N" <<'PY'
import json, os, subprocess, sys
r = json.load(open(sys.argv[1]))
assert r["schema_version"] >= 3
assert r["run"]["judged"] == ["slow", "status", "failing"], r["run"]
assert os.path.isabs(r["run"]["keep_failed"]), r["run"]
case = r["cases"][0]
assert not case["passed"] and not case["all_passed"]
impls = {i["implementation"]: i for i in case["implementations"]}
assert impls["reference"]["passed"] and not impls["reference"]["judged"]

slow = impls["slow"]
assert slow["judged"] and not slow["passed"] and slow["end"] == "timed_out", slow["end"]
runs = {run["label"]: run for run in slow["runs"]}
assert runs["multi"]["end"] == "completed", runs["multi"]   # the finished run stays, scored
assert runs["multi"]["scores"]["markov_rel_error"] < 1e-9, runs["multi"]["scores"]
assert slow["scores"]["multi.markov_rel_error"] < 1e-9
late = runs["concatenated"]
assert late["end"] == "timed_out" and late["status"] == "timed_out" and late["scores"] is None
assert late["samples"] == int(sys.argv[2])
assert len(slow["errors"]) == 1, slow["errors"]
error = slow["errors"][0]
assert error.startswith("run 'concatenated' of multi-dataset/vs-concatenation timed out: "), error
assert "timed out after 20 s" in error and "--impl-timeout" in error, error
assert os.path.isfile(os.path.join(late["kept_dir"], "dataset.h5")), late

status = impls["status"]
assert status["passed"] and status["end"] == "completed", status["message"]
for run in status["runs"]:
    assert run["status"] == "ill-conditioned" and run["status_source"] == "model_file", run
    assert run["message"] == "peer: cond 3.2e13", run["message"]
    assert run["seconds"] == 0.125 and run["seconds_source"] == "model_file", run
    assert run["wall_seconds"] > 0, run
ref_run = impls["reference"]["runs"][0]
assert ref_run["status"] == "success" and ref_run["status_source"] == "implementation", ref_run

failing = impls["failing"]
assert failing["end"] == "failed" and len(failing["errors"]) == 2, failing["errors"]
assert "exited with status 4: peer_impl: fail-always" in failing["errors"][0], failing["errors"]
for run in failing["runs"]:
    assert run["end"] == "failed", run
    assert os.path.isfile(os.path.join(run["kept_dir"], "dataset.h5")), run
    assert subprocess.run(run["rerun_command"], shell=True, capture_output=True).returncode == 4
print("three peers: ok;", error[:150])
PY

# Judging the reference (and the peer that passes) makes the others comparisons: their failures
# are reported, the exit status is 0.
rc=0
"$LOCOID" suite --no-data --cases "$CASES" --judge reference,status \
  --impl status="$(peer own-status)" --impl failing="$(peer fail-always)" \
  -o judged >judged.txt 2>judged.err || rc=$?
[[ $rc -eq 0 ]] || fail "--judge reference,status exited $rc: $(cat judged.err)"
grep -q 'for reference, status (judged): 1 passed, 0 failed, 0 not run' judged.txt ||
  fail "summary: $(tail -1 judged.txt)"
grep -q '^judged      status: 1 passed, 0 missed, 0 errored, 0 not run' judged.txt ||
  fail "summary: $(tail -7 judged.txt)"
grep -q '^comparison  failing: 0 passed, 0 missed, 1 errored, 0 not run' judged.txt ||
  fail "summary: $(tail -7 judged.txt)"
"$PY" - judged/results.json <<'PY'
import json, sys
r = json.load(open(sys.argv[1]))
assert r["summary"]["judged"] == ["reference", "status"], r["summary"]
assert r["summary"]["comparison_failures"] == {"failing": ["multi-dataset/vs-concatenation"]}
case = r["cases"][0]
assert case["passed"] and not case["all_passed"], case
impls = {i["implementation"]: i for i in case["implementations"]}
assert not impls["failing"]["judged"] and not impls["failing"]["passed"]
assert "rerun_command" not in impls["failing"]["runs"][0]  # no --keep-failed
assert "--keep-failed DIR keeps them" in impls["failing"]["errors"][0]
PY

# With --baseline a regression of any implementation exits 1, judged or not.
"$LOCOID" suite --no-data --cases "$CASES" --impl peer="$(peer own-status)" -o base \
  --save-baseline base.json >/dev/null 2>&1 || fail "baseline run failed"
rc=0
"$LOCOID" suite --no-data --cases "$CASES" --judge reference --impl peer="$(peer fail-always)" \
  --baseline base.json -o regressed >regressed.txt 2>&1 || rc=$?
[[ $rc -eq 1 ]] || fail "a comparison's regression exited $rc, expected 1"
grep -q '^regression: multi-dataset/vs-concatenation / peer: passed' regressed.txt ||
  fail "no regression line: $(cat regressed.txt)"

expect_error 1 "" -- suite --no-data --judge nosuch -o x
rm -rf x
finish
