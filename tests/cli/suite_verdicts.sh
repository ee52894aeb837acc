#!/usr/bin/env bash
# `locoid suite`'s four verdicts (docs/suite.md, "Verdicts"; issue 26): a case that no judged
# implementation ran is "not run", never passed, and a judged implementation that ran no case
# fails the run; a score of another quantity (singular values of another matrix) is shown as "not
# comparable", not judged; a model file's seconds_<stage> attributes are the run's stage times,
# null where absent. The last part needs the DaISy data (skipped with a message without them).
IMPLS="$(cd "$(dirname "$0")/impls" && pwd)"
DATA="$(cd "$(dirname "$0")/../../.." && pwd)/shared/data"
source "$(dirname "$0")/lib.sh" "$1"
peer() { echo "$PY $IMPLS/peer_impl.py $1 {dataset} {model} {order} {block_rows}"; }

# The order-selection cases use reference-only options: `mine` is never called.
rc=0
"$LOCOID" suite --no-data --cases 'order-selection/*' -o order --impl mine='false {dataset} {model}' \
  >order.txt 2>order.err || rc=$?
[[ $rc -eq 1 ]] || fail "order-selection with --impl mine exited $rc, expected 1"
grep -q 'nothing was judged: mine ran none of the 3 cases (3 reference-only options' order.err ||
  fail "no 'nothing was judged' line: $(cat order.err)"
grep -q '^judged      mine: 0 passed, 0 missed, 0 errored, 3 not run' order.txt ||
  fail "summary: $(tail -4 order.txt)"
grep -q 'for mine (judged): 0 passed, 0 failed, 3 not run by a judged implementation' order.txt ||
  fail "summary: $(tail -1 order.txt)"
"$PY" - order/results.json <<'PY'
import json, sys
r = json.load(open(sys.argv[1]))
assert r["schema_version"] >= 4
assert (r["summary"]["passed"], r["summary"]["failed"], r["summary"]["not_run"]) == (0, 0, 3), r["summary"]
mine = [i for i in r["summary"]["implementations"] if i["name"] == "mine"][0]
assert mine["judged"] and mine["not_run"] == 3 and mine["passed"] == 0, mine
for case in r["cases"]:
    assert case["verdict"] == "not_run" and not case["passed"], case["verdict"]
    assert {n["implementation"] for n in case["not_run"]} >= {"mine"}, case["not_run"]
    assert case["implementations"][0]["verdict"] == "passed"  # the reference, a comparison
PY

# The same with a built-in judged: slicot runs no stability case.
rc=0
"$LOCOID" suite --no-data --judge slicot --cases 'stability/*' -o stab >stab.txt 2>stab.err || rc=$?
[[ $rc -eq 1 ]] || fail "--judge slicot over stability/* exited $rc, expected 1"
grep -q 'nothing was judged: slicot ran none of the 6 cases' stab.err || fail "$(cat stab.err)"

# An implementation that errors on some runs: errored, not missed; the others' verdicts stand.
rc=0
"$LOCOID" suite --no-data --cases 'multi-dataset/vs-concatenation' --impl some="$(peer fail-sometimes)" \
  -o some >some.txt 2>some.err || rc=$?
[[ $rc -eq 1 ]] || fail "an implementation that errors on one run exited $rc, expected 1"
grep -q '^judged      some: 0 passed, 0 missed, 1 errored, 0 not run' some.txt ||
  fail "summary: $(tail -6 some.txt)"
"$PY" - some/results.json <<'PY'
import json, sys
r = json.load(open(sys.argv[1]))
case = r["cases"][0]
impl = case["implementations"][-1]
ends = {run["label"]: run["end"] for run in impl["runs"]}
assert ends == {"multi": "completed", "concatenated": "failed"}, ends
assert impl["verdict"] == "errored" and case["verdict"] == "errored", impl["verdict"]
assert case["implementations"][0]["verdict"] == "passed"  # the reference, a comparison
assert (r["summary"]["passed"], r["summary"]["failed"], r["summary"]["not_run"]) == (0, 1, 0)
print("fail-sometimes:", impl["verdict"], ends)
PY

if [[ ! -d "$DATA/daisy" ]]; then
  echo "skipped the DaISy part: no $DATA/daisy (the team's shared data folder)"
  finish
  exit 0
fi
rc=0
"$LOCOID" suite --data "$DATA" --cases 'daisy/cd-player-arm' --impl era="$(peer other-sv)" \
  -o sv >sv.txt 2>sv.err || rc=$?
grep -q 'sval_rel_diff_to_published=[^ ]* (not comparable)' sv.txt || fail "summary: $(cat sv.txt)"
"$PY" - sv/results.json <<'PY'
import json, sys
r = json.load(open(sys.argv[1]))
case = r["cases"][0]
era = [i for i in case["implementations"] if i["implementation"] == "era"][0]
assert "sval_rel_diff_to_published" in era["not_comparable"], era
assert "output-hankel" in era["not_comparable"]["sval_rel_diff_to_published"]
assert not any(f.startswith("sval_rel_diff_to_published") for f in era["failures"]), era["failures"]
run = era["runs"][0]
assert run["singular_values_of"] == "output-hankel" and run["method"] == "hankel-svd (test)"
stages = run["stage_seconds"]
assert stages["svd"] is not None and stages["total"] is not None, stages
assert stages["hankel"] is None and stages["rfactor"] is None, stages
ref = [i for i in case["implementations"] if i["implementation"] == "reference"][0]
assert ref["not_comparable"] == {} and ref["runs"][0]["singular_values_of"] == "po-moesp"
assert all(v is not None for v in ref["runs"][0]["stage_seconds"].values())
assert "sval_rel_diff_to_published" in case["measures"]
print("other singular values:", era["verdict"], era["not_comparable"])
PY
finish
