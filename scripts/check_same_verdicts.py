#!/usr/bin/env python3
"""Checks that two results.json files of `locoid suite` (the same cases, e.g. run with
OPENBLAS_NUM_THREADS=1 and 2) give the same verdict for every case and for every implementation
of every case (docs/suite.md, "Baselines"): a user's machine chooses the BLAS thread count, so no
verdict may depend on it. Prints one line per difference and exits 1 if there is any; exit 2 for
a file that cannot be read."""

import json
import sys


def verdicts(path):
    """{(case, implementation or "(case)"): verdict} of a results.json (schema version >= 4)."""
    try:
        with open(path, encoding="utf-8") as f:
            results = json.load(f)
        out = {}
        for case in results["cases"]:
            out[(case["name"], "(case)")] = case["verdict"]
            for impl in case["implementations"]:
                out[(case["name"], impl["implementation"])] = impl["verdict"]
            for not_run in case.get("not_run", []):
                out[(case["name"], not_run["implementation"])] = "not_run"
        return out
    except (OSError, ValueError, KeyError, TypeError) as e:
        print(f"check_same_verdicts: {path}: expected a results.json of schema version 4 or "
              f"later, found {type(e).__name__}: {e} (hint: run `locoid suite -o OUT` first)",
              file=sys.stderr)
        sys.exit(2)


def main(argv):
    if len(argv) != 3:
        print("usage: check_same_verdicts.py A/results.json B/results.json", file=sys.stderr)
        return 2
    a, b = verdicts(argv[1]), verdicts(argv[2])
    differences = [f"{case} / {impl}: {a.get(key, 'absent')} in {argv[1]}, "
                   f"{b.get(key, 'absent')} in {argv[2]}"
                   for key in sorted(set(a) | set(b)) if a.get(key) != b.get(key)
                   for case, impl in [key]]
    for line in differences:
        print("different verdict: " + line)
    print(f"check_same_verdicts: {len(a)} verdicts compared, {len(differences)} different")
    return 1 if differences else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
