"""Checks what `scripts/run_main.sh --list` printed in a clone without data (.ci/run): every
stderr line is one note for one skipped group, naming its cases, saying they were skipped and how
to fetch their data; at least one case was skipped; the cases listed and those the notes name
are, together and without overlap, the battery listed with the data (ALL). When the battery was
listed without data too (ALL_STDERR holds notes: a clone with no data folder anywhere), the
listed cases must be that battery and the skipped ones the cases its own notes name.
Usage: check_skip_notes.py STDOUT STDERR ALL [ALL_STDERR]"""
import re
import sys

NOTE = re.compile(r"^locoid: note: (?P<cases>.+?) skipped: .*scripts/fetch_data\.sh.*$")


CASE = re.compile(r"^(?P<name>[a-z][a-z0-9-]*/\S+)(  |$)")


def case_names(path):
    """The case of every line that starts with one (GROUP/NAME, then two spaces); the other lines
    (bootstrap's, the build's) are not cases."""
    with open(path, encoding="utf-8") as f:
        return [m["name"] for m in map(CASE.match, f.read().splitlines()) if m]


def noted_cases(path, failures):
    """The cases the notes of a stderr file name; a line that is not such a note is a failure."""
    skipped = []
    with open(path, encoding="utf-8") as f:
        for line in f.read().splitlines():
            match = NOTE.match(line)
            if not match:
                failures.append(
                    f"not a one-line note naming skipped cases and scripts/fetch_data.sh: {line!r}")
                continue
            skipped += re.split(r", | and ", match["cases"])
            print(f"ok: {line}")
    return skipped


def main():
    stdout, stderr, every = sys.argv[1:4]
    failures = []
    skipped = noted_cases(stderr, failures)
    listed, battery = case_names(stdout), case_names(every)
    if len(sys.argv) > 4:
        # The battery's own notes: the real-data cases it could not list either.
        battery += noted_cases(sys.argv[4], failures)
    if not skipped:
        failures.append("no note: without data the real-data cases must be skipped with one")
    for name in sorted(set(skipped)):
        if skipped.count(name) > 1:
            failures.append(f"{name} is named by more than one note")
    if set(listed) & set(skipped):
        failures.append(f"listed and also skipped: {sorted(set(listed) & set(skipped))}")
    found = set(listed) | set(skipped)
    if found != set(battery):
        failures.append(
            f"listed + skipped ({len(found)}) is not the battery ({len(battery)}): "
            f"missing {sorted(set(battery) - found)}, unknown {sorted(found - set(battery))}")
    for failure in failures:
        print(f"FAIL: {failure}", file=sys.stderr)
    if failures:
        sys.exit(1)
    print(f"ok: {len(listed)} cases listed, {len(skipped)} skipped with a note, "
          f"{len(battery)} in the battery")


if __name__ == "__main__":
    main()
