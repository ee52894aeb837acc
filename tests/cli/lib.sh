# Shared helpers of the tests/cli shell tests. Usage: source lib.sh "$locoid"
set -euo pipefail
LOCOID="$(realpath "$1")"
PY=/usr/bin/python3  # Debian's python, which has numpy and h5py
WORK="$(mktemp -d "${TMPDIR:-/tmp}/locoid-cli-test.XXXXXX")"
trap 'rm -rf "$WORK"' EXIT
cd "$WORK"
FAILURES=0

fail() {
  echo "FAIL: $*" >&2
  FAILURES=$((FAILURES + 1))
}

# expect_error CODE OUTPUT -- ARGS...: `locoid ARGS` must exit with CODE (no signal), print exactly
# one line on stderr that starts with "locoid: error:", and leave neither OUTPUT nor a temporary
# file behind.
expect_error() {
  local code="$1" output="$2"
  shift 3
  local rc=0
  "$LOCOID" "$@" >stdout.txt 2>stderr.txt || rc=$?
  local lines
  lines=$(wc -l <stderr.txt)
  if [[ $rc -ne $code ]]; then
    fail "locoid $*: exit code $rc, expected $code; stderr: $(cat stderr.txt)"
  elif [[ $lines -ne 1 ]]; then
    fail "locoid $*: $lines stderr lines, expected 1:"$'\n'"$(cat stderr.txt)"
  elif ! grep -q '^locoid: error: ' stderr.txt; then
    fail "locoid $*: stderr does not start with 'locoid: error: ': $(cat stderr.txt)"
  else
    echo "ok ($rc): locoid $* -> $(cat stderr.txt)"
  fi
  if [[ -n "$output" && -e "$output" ]]; then
    fail "locoid $*: left $output behind"
    rm -rf "$output"
  fi
  if compgen -G "*.tmp*" >/dev/null || compgen -G "*/*.tmp*" >/dev/null; then
    fail "locoid $*: left a temporary file behind: $(ls ./*.tmp* ./*/*.tmp* 2>/dev/null)"
  fi
}

finish() {
  if [[ $FAILURES -ne 0 ]]; then
    echo "$FAILURES check(s) failed" >&2
    exit 1
  fi
  echo "all checks passed"
}
