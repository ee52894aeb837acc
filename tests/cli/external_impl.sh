#!/usr/bin/env bash
# Issue 6 acceptance: `locoid suite --impl NAME='CMD {dataset} {model} {order} {block_rows}'`
# scores an external implementation (tests/cli/impls/numpy_po_moesp.py, an independent numpy
# PO-MOESP) beside the reference, and every way a broken one can fail (non-zero exit, crash,
# timeout, no model file, a file that is not HDF5, a model of the wrong shape) is recorded as that
# case's failure while the suite carries on.
IMPLS="$(cd "$(dirname "$0")/impls" && pwd)"
source "$(dirname "$0")/lib.sh" "$1"

# The noise-free cases the numpy implementation must pass, and one reference-only case that it
# must not run. --no-data keeps the run independent of ../shared/data.
rc=0
"$LOCOID" suite --no-data --cases 'exactness/n[14]-*' \
  --impl mine="$PY $IMPLS/numpy_po_moesp.py {dataset} {model} {order} {block_rows}" \
  -o good >good.txt 2>good.err || rc=$?
[[ $rc -eq 0 ]] || fail "suite with numpy_po_moesp exited $rc: $(cat good.err) $(tail -5 good.txt)"
"$PY" - good/results.json <<'PY'
import json, sys
r = json.load(open(sys.argv[1]))
assert r["schema_version"] >= 2
names = [i["name"] for i in r["run"]["implementations"]]
assert names == ["reference", "slicot", "slicot-moesp", "slicot-n4sid", "mine"], names
for case in r["cases"]:
    impls = {i["implementation"]: i for i in case["implementations"]}
    assert case["applies_to"] == ["reference", "slicot", "slicot-moesp", "slicot-n4sid", "mine"], case["applies_to"]
    mine = impls["mine"]
    assert mine["passed"], (case["name"], mine["message"])
    # Scored exactly like the reference: Markov error to rounding, agreement with the reference.
    assert mine["scores"]["markov_rel_error"] < 1e-9, mine["scores"]
    assert mine["scores"]["markov_rel_diff_to_reference"] < 1e-8, mine["scores"]
    assert "numpy_po_moesp: n = " in mine["stderr"], mine["stderr"]
    assert mine["runs"][0]["block_rows"] > 0
print("numpy_po_moesp passed", len(r["cases"]), "cases")
PY

# A reference-only case is not run by other implementations: "not run" for them, and the judged
# `mine`, which then ran nothing, fails the run (tests/cli/suite_verdicts.sh has more).
rc=0
"$LOCOID" suite --no-data --cases 'bd-method/exact' \
  --impl mine="$PY $IMPLS/numpy_po_moesp.py {dataset} {model} {order} {block_rows}" -o refonly \
  >/dev/null 2>refonly.err || rc=$?
[[ $rc -eq 1 ]] || fail "bd-method/exact with a judged --impl exited $rc, expected 1"
grep -q 'nothing was judged: mine ran none of the 1 cases' refonly.err || fail "$(cat refonly.err)"
"$PY" - refonly/results.json <<'PY'
import json, sys
c = json.load(open(sys.argv[1]))["cases"][0]
assert c["applies_to"] == ["reference"] and c["reference_only"], c["applies_to"]
assert [i["implementation"] for i in c["implementations"]] == ["reference"]
assert c["verdict"] == "not_run" and not c["passed"], c["verdict"]
assert "mine" in [n["implementation"] for n in c["not_run"]], c["not_run"]
PY

# Six broken implementations at once: each fails every case with its own clear message, the
# built-ins still pass, and the suite exits 1 (cases failed) after writing results.json.
args=()
for mode in exit crash hang nomodel garbage wrongshape; do
  args+=(--impl "$mode=$PY $IMPLS/broken_impl.py $mode {dataset} {model} {order} {block_rows}")
done
rc=0
# The limit is far above a Python start-up on a loaded machine, far below the hang's hour.
"$LOCOID" suite --no-data --cases 'exactness/n1-*' --impl-timeout 20 "${args[@]}" -o bad \
  >bad.txt 2>bad.err || rc=$?
[[ $rc -eq 1 ]] || fail "suite with broken implementations exited $rc, expected 1"
grep -q '^locoid: error: 1 of 1 cases failed for exit, crash, hang, nomodel, garbage, wrongshape (judged' bad.err ||
  fail "unexpected stderr: $(cat bad.err)"
"$PY" - bad/results.json <<'PY'
import json, sys
case = json.load(open(sys.argv[1]))["cases"][0]
impls = {i["implementation"]: i for i in case["implementations"]}
assert impls["reference"]["passed"] and impls["slicot"]["passed"]
expected = {
    "exit": "exited with status 3: broken_impl: giving up on purpose",
    "crash": "killed by signal 11",
    "hang": "timed out after 20 s",
    "nomodel": "wrote no model file",
    "garbage": "invalid model file",
    "wrongshape": "C is 2 x 1, expected 1 x 1",
}
for name, text in expected.items():
    i = impls[name]
    assert not i["passed"], name
    assert text in i["message"], (name, i["message"])
    print(f"ok: {name}: {i['message'][:110]}")
assert "giving up on purpose" in impls["exit"]["stderr"]
PY

# Bad --impl values are usage errors with one clear line.
expect_error 1 "" -- suite --no-data --impl 'no-placeholders=true' -o x
expect_error 1 "" -- suite --no-data --impl 'reference=x {dataset} {model}' -o x
expect_error 1 "" -- suite --no-data --impl-timeout 0 -o x
rm -rf x

finish
