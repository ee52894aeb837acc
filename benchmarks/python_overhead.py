#!/usr/bin/env python3
"""Per-run overhead of a Python implementation in the suite: in process (locoid.suite.run with a
function) against the command-template path (--impl 'python3 script {dataset} {model} ...').

Both implementations do no identification: they return a zero model of the order asked for, so
that a run's wall time (results.json runs[].wall_seconds, measured by the suite around the
implementation's call) is the overhead alone: for the function, the arrays handed to Python,
the call and the check of what it returns; for the command, the dataset file, the interpreter's
start-up with numpy and h5py, the model file and its check.

    PYTHONPATH=build/python /usr/bin/python3 benchmarks/python_overhead.py [--cases GLOB]
        [--repeat 3]

Prints the minimum, median and maximum per-run wall time of each path over `repeat` suite runs
(target for the function: < 5 ms per run), and the load average: on a loaded machine single
runs are preempted (the maximum), the median is the figure to quote.
"""

import argparse
import os
import statistics
import sys
import tempfile
import textwrap

import numpy as np

import locoid

SCRIPT = textwrap.dedent("""\
    import sys, h5py, numpy as np
    dataset, model, order = sys.argv[1], sys.argv[2], int(sys.argv[3])
    with h5py.File(dataset, "r") as d:
        e = d["experiments/000"]
        m, p = e["u"].shape[1], e["y"].shape[1]
    n = order or 1
    with h5py.File(model, "w") as f:
        f.attrs["format"], f.attrs["version"] = "locoid-model", 1
        f.attrs["implementation"], f.attrs["seconds"] = "zero", 0.0
        g = f.create_group("model")
        for name, shape in [("A", (n, n)), ("B", (n, m)), ("C", (p, n)), ("D", (p, m))]:
            g[name] = np.zeros(shape)
    """)


def zero_model(experiments, order, block_rows):
    u, y = experiments[0]
    n = order or 1
    return {"A": np.zeros((n, n)), "B": np.zeros((n, u.shape[1])),
            "C": np.zeros((y.shape[1], n)), "D": np.zeros((y.shape[1], u.shape[1]))}


def wall_seconds(results, implementation):
    return [run["wall_seconds"] for case in results["cases"]
            for i in case["implementations"] if i["implementation"] == implementation
            for run in i["runs"]]


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--cases", default="exactness/*")
    parser.add_argument("--repeat", type=int, default=3)
    args = parser.parse_args()
    seconds = {"function": [], "command": []}
    with tempfile.TemporaryDirectory() as tmp:
        script = os.path.join(tmp, "zero_model.py")
        with open(script, "w") as f:
            f.write(SCRIPT)
        for _ in range(args.repeat):
            results = locoid.suite.run(
                {"function": zero_model,
                 "command": f"{sys.executable} {script} {{dataset}} {{model}} {{order}}"},
                cases=args.cases, judge="reference", out=os.path.join(tmp, "out"))
            for name, values in seconds.items():
                values += wall_seconds(results, name)
    print(f"cases {args.cases!r} x {args.repeat}, {results['machine']['hostname']}, "
          f"OPENBLAS_NUM_THREADS={results['machine']['openblas_num_threads']}, "
          f"load average {os.getloadavg()[0]:.1f}")
    print(f"{'path':<10} {'runs':>5} {'min ms':>10} {'median ms':>10} {'max ms':>10}")
    for name, values in seconds.items():
        print(f"{name:<10} {len(values):>5} {1e3 * min(values):>10.3f} "
              f"{1e3 * statistics.median(values):>10.3f} {1e3 * max(values):>10.3f}")


if __name__ == "__main__":
    main()
