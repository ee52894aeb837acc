#!/usr/bin/env bash
# scripts/fetch_data.sh against a local mirror built from the data folder (no network here): a
# file:// mirror laid out as the real sources are (DaISy's .dat.gz, SLICOT's Ident_results.zip,
# the raw files of the two GitHub repositories), then a local HTTP server on 127.0.0.1 serving a
# copy with one corrupted and two truncated files. Checks: the fetched tree has every file of the
# manifest with its checksum and the licences beside it; `locoid suite` finds it by default, lists
# every case of the battery and runs every real-data group on it; a rerun fetches nothing; a
# wrong checksum or a truncated download is refused and leaves nothing behind.
# Usage: fetch_data_test.sh LOCOID_EXE DATA_DIR (skips, exit 77, without the data folder).
set -euo pipefail
top="$(cd "$(dirname "$0")/../.." && pwd)"
locoid="$(realpath "$1")"
data="${LOCOID_DATA:-$2}"
fetch="$top/scripts/fetch_data.sh"
manifest="$top/scripts/data_manifest.txt"
if [[ ! -d "$data/daisy" || ! -d "$data/mocap" ]]; then
  echo "skipped: no data folder at $data to build the mirror from (scripts/fetch_data.sh, docs/data.md)"
  exit 77
fi
work="$(mktemp -d "${TMPDIR:-/tmp}/locoid-fetch-test.XXXXXX")"
server=""
trap '[[ -z "$server" ]] || kill "$server" 2>/dev/null; rm -rf "$work"' EXIT
failures=0
fail() {
  echo "FAIL: $*" >&2
  failures=$((failures + 1))
}
# no_leftovers DIR: no temporary folder of fetch_data.sh is left in DIR.
no_leftovers() {
  if compgen -G "$1/.fetch.*" >/dev/null; then fail "left behind: $(ls -d "$1"/.fetch.*)"; fi
}

# The mirror: SOURCE/REMOTE for every manifest line, compressed or archived as the source has it.
mirror="$work/mirror"
while read -r sha source remote path; do
  [[ -z "$sha" || "$sha" == \#* ]] && continue
  if [[ "$remote" == *.zip:* ]]; then
    archive="$mirror/$source/${remote%%:*}"
    mkdir -p "$(dirname "$archive")"
    (cd "$(dirname "$data/$path")" && zip -q -X "$archive" "$(basename "$path")")
  elif [[ "$remote" == *.gz ]]; then
    mkdir -p "$(dirname "$mirror/$source/$remote")"
    gzip -c -n "$data/$path" >"$mirror/$source/$remote"
  else
    mkdir -p "$(dirname "$mirror/$source/$remote")"
    cp "$data/$path" "$mirror/$source/$remote"
  fi
done <"$manifest"
files=$(grep -vc '^#' "$manifest")

# 1. The whole fetch from file://.
out="$work/data"
if ! "$fetch" --dest "$out" --mirror "file://$mirror" >"$work/log" 2>&1; then
  fail "fetch from file://$mirror failed: $(cat "$work/log")"
fi
grep -q "fetch_data: $files fetched, 0 already there, 0 refused" "$work/log" ||
  fail "first fetch: expected $files fetched: $(tail -1 "$work/log")"
grep -v '^#' "$manifest" | awk '{print $1 "  " $4}' >"$work/sums"
(cd "$out" && sha256sum --quiet -c "$work/sums") >"$work/check" 2>&1 ||
  fail "fetched files with a wrong checksum: $(cat "$work/check")"
grep -q "CC BY-NC 4.0" "$out/LICENCES.md" || fail "no Bandai licence in LICENCES.md"
grep -q "CC BY-NC 4.0" "$work/log" || fail "the licences were not printed"
grep -q "mocap.cs.cmu.edu" "$out/LICENCES.md" || fail "no CMU acknowledgement in LICENCES.md"
no_leftovers "$out"

# 2. After the fetch every case runs: the suite finds the fetched folder (LOCOID_DATA, the first
# place it looks) and lists the same cases as with the data folder the mirror was made from (all
# of the battery, the real-data ones included), with no note of a skipped one. Every real-data
# group then runs on the fetched files against the committed full baseline (the same verdicts and
# scores as on the data folder, or the run fails): the DaISy cases (every DaISy file and SLICOT
# result), locomotion/bandai and synthesis/bandai (the Bandai walks), and of the generality group
# one set (its other sets are more files of the same kind, checksummed above; all ten take 40 s,
# ten times that under the sanitizers).
LOCOID_DATA="$data" "$locoid" suite --list >"$work/list.data" 2>/dev/null || fail "suite --list failed"
LOCOID_DATA="$out" "$locoid" suite --list >"$work/list" 2>"$work/list.err" || fail "suite --list failed"
cmp -s "$work/list" "$work/list.data" ||
  fail "suite --list with the fetched data differs from the data folder's: $(diff "$work/list" "$work/list.data")"
for c in daisy/cd-player-arm daisy/powerplant daisy/cd-player-arm-bd locomotion/bandai synthesis/bandai \
  generality/bandai-normal generality/cmu-131; do
  grep -q "^$c " "$work/list" || fail "suite --list with the fetched data has no $c"
done
[[ ! -s "$work/list.err" ]] || fail "suite --list with the fetched data printed: $(cat "$work/list.err")"
cases=$(wc -l <"$work/list")
baseline="$(dirname "$0")/../../reports/baseline/full.json"
for glob in 'daisy/*' '*/bandai' 'generality/elderly'; do
  LOCOID_DATA="$out" "$locoid" suite --cases "$glob" --baseline "$baseline" -o "$work/suite" \
    >"$work/suite.log" 2>&1 || fail "$glob on the fetched data: $(tail -5 "$work/suite.log")"
  grep -q " 0 regressions," "$work/suite.log" ||
    fail "$glob on the fetched data: $(grep '^baseline' "$work/suite.log")"
done

# 3. A rerun fetches nothing; without --dest and LOCOID_DATA it uses $XDG_DATA_HOME/locoid/data,
# the last folder of the suite's search order (the folder is moved there for this run).
mkdir -p "$work/xdg/locoid"
mv "$out" "$work/xdg/locoid/data"
env -u LOCOID_DATA XDG_DATA_HOME="$work/xdg" "$fetch" --mirror "file://$mirror" >"$work/log" 2>&1 ||
  fail "rerun failed: $(cat "$work/log")"
grep -q "fetch_data: 0 fetched, $files already there, 0 refused or failed, in $work/xdg/locoid/data" \
  "$work/log" || fail "rerun into the XDG folder: expected nothing fetched: $(tail -1 "$work/log")"
mv "$work/xdg/locoid/data" "$out"

# 4. Over HTTP from 127.0.0.1, a mirror with a corrupted file (one byte changed), a truncated one
# and a truncated .gz: each is refused, the rest fetched, nothing left behind.
bad="$work/bad-mirror"
cp -r "$mirror" "$bad"
corrupt=mocap/bandai_namco_dataset2/dataset-2_walk_normal_001.bvh
truncated=mocap/cmu_subject131_bvh11/131_01.bvh
truncated_gz=daisy/dryer.dat
printf '\001' | dd of="$bad/bandai/dataset/Bandai-Namco-Research-Motiondataset-2/data/$(basename "$corrupt")" \
  bs=1 seek=100 conv=notrunc status=none
truncate -s 4096 "$bad/bvh11/resources/131_01.bvh"
truncate -s 200 "$bad/daisy/mechanical/dryer.dat.gz"
rm "$out/$corrupt" "$out/$truncated" "$out/$truncated_gz" "$out/daisy/ballbeam.dat"
(cd "$bad" && exec python3 -m http.server --bind 127.0.0.1 0 >"$work/http.log" 2>&1) &
server=$!
port=""
for _ in $(seq 50); do
  port=$(sed -n 's/.*port \([0-9]*\).*/\1/p' "$work/http.log" | head -1)
  [[ -n "$port" ]] && break
  sleep 0.1
done
[[ -n "$port" ]] || { fail "the HTTP server did not start: $(cat "$work/http.log")"; exit 1; }
rc=0
"$fetch" --dest "$out" --mirror "http://127.0.0.1:$port" >"$work/log" 2>&1 || rc=$?
[[ $rc -eq 1 ]] || fail "fetch from the bad mirror: exit $rc, expected 1: $(cat "$work/log")"
grep -q "fetch_data: 1 fetched, $((files - 4)) already there, 3 refused or failed" "$work/log" ||
  fail "bad mirror: expected 1 fetched and 3 refused: $(tail -1 "$work/log")"
grep -q "refused: $corrupt from http://127.0.0.1:$port/.* has SHA-256" "$work/log" ||
  fail "the corrupted $corrupt was not refused: $(cat "$work/log")"
grep -q "refused: $truncated " "$work/log" || fail "the truncated $truncated was not refused"
grep -q "failed: $truncated_gz: cannot download and gunzip" "$work/log" ||
  fail "the truncated $truncated_gz.gz was not refused"
for f in "$corrupt" "$truncated" "$truncated_gz"; do
  [[ ! -e "$out/$f" ]] || fail "the refused $f was kept"
done
cmp -s "$out/daisy/ballbeam.dat" "$data/daisy/ballbeam.dat" || fail "ballbeam.dat not fetched over HTTP"
no_leftovers "$out"

# 5. A bad URL (nothing served there) fails with a message and leaves nothing.
rc=0
"$fetch" --dest "$out" --mirror "file://$work/no-such-mirror" >"$work/log" 2>&1 || rc=$?
[[ $rc -eq 1 ]] || fail "fetch from a missing mirror: exit $rc, expected 1"
grep -q "failed: $corrupt: cannot download file://$work/no-such-mirror/bandai/" "$work/log" ||
  fail "no message for a missing mirror: $(cat "$work/log")"
no_leftovers "$out"

if [[ $failures -gt 0 ]]; then
  echo "$failures failure(s)" >&2
  exit 1
fi
echo "ok: $files files fetched from file:// and checked; the suite lists all $cases cases with them and runs every real-data group on them against the baseline; rerun, corrupted, truncated and missing downloads handled"
