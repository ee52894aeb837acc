#!/usr/bin/env python3
"""A small numpy PO-MOESP scored beside locoid's reference, directly and in the suite.

The numpy code is tests/cli/impls/numpy_po_moesp.py (the suite's independent external
implementation), here called as Python functions in two ways: on the experiments side by side
(multi-dataset, as the reference does), and on one record made by concatenating them, as most
single-record codes do: then Hankel columns straddle the joins and one initial state must serve
for the whole record (each experiment's x0 is fitted afterwards, with A, B, C, D fixed).

    PYTHONPATH=build/python /usr/bin/python3 examples/python/numpy_po_moesp.py
"""

import os
import sys

import numpy as np

import locoid

sys.path.insert(0, os.path.join(os.path.dirname(__file__), "..", "..", "tests", "cli", "impls"))
import numpy_po_moesp as npm  # noqa: E402 (the path above)


def numpy_multi(experiments, order, block_rows):
    A, C, sv, _ = npm.identify_ac(experiments, order or 0, block_rows)
    B, D, x0 = npm.identify_bd_x0(experiments, A, C)
    return {"A": A, "B": B, "C": C, "D": D, "x0": x0, "singular_values": sv}


def numpy_concatenated(experiments, order, block_rows):
    record = [(np.vstack([u for u, _ in experiments]), np.vstack([y for _, y in experiments]))]
    A, C, sv, n = npm.identify_ac(record, order or 0, block_rows)
    B, D, _ = npm.identify_bd_x0(record, A, C)
    forced = locoid.Model(A=A, B=B, C=C, D=D)
    x0 = []
    for u, y in experiments:  # y - (response from x0 = 0) = O_N x0, O_N = [C; C A; ...]
        rows, power = [], np.eye(n)
        for _ in range(len(y)):
            rows.append(C @ power)
            power = A @ power
        free = y - forced.simulate(u)
        x0.append(np.linalg.lstsq(np.vstack(rows), free.ravel(), rcond=None)[0])
    return {"A": A, "B": B, "C": C, "D": D, "x0": x0, "singular_values": sv}


def main():
    keys = ["markov_rel_error", "eig_match_error", "fit_percent_mean"]
    print(f"{'data':<16} {'implementation':<20}" + "".join(f"{k:>18}" for k in keys))
    for label, snr in [("noise-free", float("inf")), ("30 dB", 30.0)]:
        data = locoid.synth.lti(states=4, inputs=2, outputs=3, experiments=3, samples=120,
                                samples_max=300, snr=snr, seed=1)
        models = {"reference": locoid.identify(data, order=4, block_rows=8),
                  "numpy multi": numpy_multi(data.experiments, 4, 8),
                  "numpy concatenated": numpy_concatenated(data.experiments, 4, 8)}
        for name, model in models.items():
            scores = locoid.score(model, data)
            print(f"{label:<16} {name:<20}" + "".join(f"{scores[k]:>18.3g}" for k in keys))

    results = locoid.suite.run({"numpy-multi": numpy_multi, "numpy-concat": numpy_concatenated},
                               cases="multi-dataset/*")
    print(f"\nlocoid.suite.run, cases multi-dataset/*: {results['verdict']['status']} "
          f"({results['verdict']['message'] or 'every judged case passed'})")
    for case in results["cases"]:
        for i in case["implementations"]:
            runs = ", ".join(
                f"{r['label']} Markov {r['scores']['markov_rel_error']:.2g}"
                f" in {1e3 * r['wall_seconds']:.1f} ms" if r["scores"] else
                f"{r['label']} {r['end']}: {r['message']}" for r in i["runs"])
            print(f"  {case['name']:<26} {i['implementation']:<14} "
                  f"{'pass' if i['passed'] else 'FAIL'}  {runs}")


if __name__ == "__main__":
    main()
