#!/usr/bin/env bash
# `locoid identify`, `learn` and `suite` draw their progress on stderr when it is a terminal
# (driven here through a pseudo-terminal, stderr_on_pty.py), and write none of it when stderr is
# a file: logs and the tests that count stderr lines see the same output either way.
source "$(dirname "$0")/lib.sh" "$1"
ON_PTY="$PY $(dirname "$(realpath "${BASH_SOURCE[0]}")")/stderr_on_pty.py"

"$LOCOID" synth lti --states 3 --inputs 2 --outputs 2 --experiments 2 --samples 3000 --seed 1 \
  -o d.h5 || fail "synth lti"
"$LOCOID" synth walk --seed 1 -o w.bvh >/dev/null || fail "synth walk"

# check NAME PATTERN -- ARGS...: on a terminal, `locoid ARGS` succeeds and its terminal shows a
# line matching PATTERN; with stderr in a file, it succeeds and no line starts with "locoid NAME:".
check() {
  local name="$1" pattern="$2"
  shift 3
  $ON_PTY tty.txt "$LOCOID" "$@" >stdout.txt || fail "locoid $* on a terminal: exit $?"
  # The line is redrawn in place: \r and the erase sequence start every drawing.
  tr '\r' '\n' <tty.txt | sed 's/^\x1b\[K//' >drawn.txt
  if grep -Eq "$pattern" drawn.txt; then
    echo "ok: locoid $name on a terminal: $(grep -E "$pattern" drawn.txt | tail -1)"
  else
    fail "locoid $* on a terminal: no line matching '$pattern' in: $(cat drawn.txt)"
  fi
  "$LOCOID" "$@" >stdout.txt 2>stderr.txt || fail "locoid $* with stderr in a file: exit $?"
  if grep -q "^locoid $name:" stderr.txt || grep -q $'\r' stderr.txt; then
    fail "locoid $* drew progress into a file: $(cat stderr.txt)"
  else
    echo "ok: locoid $name with stderr in a file: no progress ($(wc -l <stderr.txt) other lines)"
  fi
}

# More samples than one chunk: a record of at most one is read whole, in moments, without progress.
check identify '^locoid identify: pass [0-9]+: [0-9]+ of 6000 samples, ' -- identify d.h5 -o m.h5 --chunk-samples 1000
check learn '^locoid learn: 7 of 7 sub-models, ' -- learn w.bvh -o lm.h5
grep -q '^locoid learn: 1 of 1 captures, ' drawn.txt || fail "learn: no captures line: $(cat drawn.txt)"
check suite '^locoid suite: 2 of 2 cases, ' -- suite --no-data --cases 'exactness/n[14]-*' -o out
grep -q '^locoid suite: 0 of 2 cases (exactness/n1-m1-p1 on reference), ' drawn.txt ||
  fail "suite: no line naming the first run: $(cat drawn.txt)"
finish
