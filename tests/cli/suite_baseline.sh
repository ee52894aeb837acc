#!/usr/bin/env bash
# `locoid suite --baseline`: a run compared with its own saved baseline passes; a baseline whose
# score the run no longer reaches makes it exit 1 with the regression named; a bad baseline file
# is one clear error before anything runs.
source "$(dirname "$0")/lib.sh" "$1"

"$LOCOID" suite --no-data --cases 'exactness/n1-*' -o run1 --save-baseline b.json >/dev/null ||
  fail "the first run failed"
cp b.json clean.json
rc=0
"$LOCOID" suite --no-data --cases 'exactness/n1-*' -o run2 --baseline b.json >out.txt 2>err.txt || rc=$?
[[ $rc -eq 0 ]] || fail "against its own baseline: exit $rc: $(cat err.txt)"
grep -q ' 0 regressions' out.txt || fail "no '0 regressions' line: $(cat out.txt)"

# The saved baseline holds no per-run records; tamper with one score of each kind.
"$PY" - b.json <<'PY'
import json, sys
b = json.load(open(sys.argv[1]))
impl = b["cases"][0]["implementations"][0]
assert "runs" not in impl and impl["implementation"] == "reference"
impl["scores"]["order"] = 2                  # other: must stay put
impl["scores"]["fit_percent_min"] = 101.5    # fit: more than 1 point above the run's 100
impl["scores"]["markov_rel_error"] = 1e-20   # error: the floor makes 1e-15 no regression
json.dump(b, open(sys.argv[1], "w"))
PY
rc=0
"$LOCOID" suite --no-data --cases 'exactness/n1-*' -o run3 --baseline b.json >out.txt 2>err.txt || rc=$?
[[ $rc -eq 1 ]] || fail "a regressed run exited $rc, expected 1"
grep -q '^locoid: error: 2 regressions against b.json' err.txt || fail "stderr: $(cat err.txt)"
grep -q 'regression: exactness/n1-m1-p1 / reference: order 2 -> 1' out.txt ||
  fail "order regression not named: $(cat out.txt)"
grep -q 'regression: exactness/n1-m1-p1 / reference: fit_percent_min 101.5 -> 100' out.txt ||
  fail "fit regression not named: $(cat out.txt)"
"$PY" -c "import json,sys; b=json.load(open('run3/results.json'))['baseline']; assert len(b['regressions']) == 2, b" ||
  fail "results.json baseline section"

# A new --impl that fails is not excused by the baseline, which has no result of it: judged, it
# is a regression (exit 1), not only a note.
IMPLS="$(cd "$(dirname "$0")/impls" && pwd)"
rc=0
"$LOCOID" suite --no-data --cases 'exactness/n1-*' -o run5 --baseline clean.json \
  --impl broken="$PY $IMPLS/broken_impl.py exit {dataset} {model} {order} {block_rows}" \
  >out.txt 2>err.txt || rc=$?
[[ $rc -eq 1 ]] || fail "a failing new --impl against the baseline exited $rc, expected 1"
grep -q '^locoid: error: 1 regressions against clean.json' err.txt || fail "stderr: $(cat err.txt)"
grep -q 'regression: exactness/n1-m1-p1 / broken: passed null -> false (not in the baseline, and fails (judged))' \
  out.txt || fail "the new failing --impl is not a regression: $(cat out.txt)"

echo '{"schema": "something-else"}' >other.json
expect_error 1 "" -- suite --no-data --cases 'exactness/n1-*' --baseline other.json -o run4
expect_error 1 "" -- suite --no-data --cases 'exactness/n1-*' --baseline missing.json -o run4
[[ ! -e run4 ]] || fail "a bad baseline still ran the suite"
finish
