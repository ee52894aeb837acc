"""locoid.suite.run with Python functions as implementations, in this process: one that passes,
one that raises, one that returns garbage, one that is slow (the per-run limit)."""

import sys
import time

import numpy as np
import pytest

import locoid

CASES = "exactness/n4-m2-p3"


def runs(results, implementation):
    """The runs of `implementation` in the one case of the results."""
    (case,) = results["cases"]
    (found,) = [i for i in case["implementations"] if i["implementation"] == implementation]
    return found


def reference(experiments, order, block_rows):
    return locoid.identify(experiments, order=order, block_rows=block_rows)


def as_dict(experiments, order, block_rows):
    model = locoid.identify(experiments, order=order, block_rows=block_rows)
    return {"A": model.A, "B": model.B, "C": model.C, "D": model.D, "x0": model.x0,
            "status": "converged", "message": "a plain dict"}


def raises(experiments, order, block_rows):
    raise RuntimeError("boom at order %s" % order)


def garbage(experiments, order, block_rows):
    return {"A": np.zeros((2, 3)), "B": 1, "C": "no", "D": None}


def slow(experiments, order, block_rows):
    time.sleep(30)


def test_python_implementations_pass_in_process(tmp_path):
    results = locoid.suite.run({"mine": reference, "plain": as_dict}, cases=CASES,
                               out=tmp_path / "out")
    assert results["verdict"]["status"] == "passed", results["verdict"]
    assert results["run"]["judged"] == ["mine", "plain"]
    mine = runs(results, "mine")
    assert mine["passed"] and mine["end"] == "completed"
    plain = runs(results, "plain")
    assert plain["passed"]
    assert {r["status"] for r in plain["runs"]} == {"converged"}
    assert {r["status_source"] for r in plain["runs"]} == {"implementation"}
    assert (tmp_path / "out" / "results.json").exists()
    names = [i["name"] for i in results["run"]["implementations"]]
    assert names[0] == "reference" and names[-2:] == ["mine", "plain"]


def test_an_exception_fails_the_run_with_its_message():
    results = locoid.suite.run({"boom": raises}, cases=CASES)
    assert results["verdict"]["status"] == "failed"
    boom = runs(results, "boom")
    assert not boom["passed"]
    messages = [r["message"] for r in boom["runs"]]
    assert messages and all("boom: raised RuntimeError: boom at order 4" in m for m in messages)
    assert {r["end"] for r in boom["runs"]} == {"failed"}


def test_garbage_fails_the_run_saying_what_is_wrong():
    results = locoid.suite.run({"junk": garbage}, cases=CASES)
    junk = runs(results, "junk")
    assert not junk["passed"]
    for r in junk["runs"]:
        assert r["end"] == "failed"
        assert "junk: returned: B: expected a real numeric array" in r["message"] or \
            "expected a 2-D array" in r["message"], r["message"]


def test_a_slow_run_is_stopped_at_the_limit():
    start = time.monotonic()
    results = locoid.suite.run({"slow": slow, "mine": reference}, cases=CASES, impl_timeout=0.5)
    assert time.monotonic() - start < 25  # not the 30 s per run that `slow` would sleep
    slow_runs = runs(results, "slow")["runs"]
    assert slow_runs and {r["end"] for r in slow_runs} == {"timed_out"}
    assert all("past the limit of 0.5 s per run" in r["message"] for r in slow_runs)
    assert runs(results, "mine")["passed"]
    assert results["verdict"]["status"] == "failed"


ZERO_MODEL = """
import sys, h5py, numpy as np
with h5py.File(sys.argv[1], "r") as d:
    m, p = d["experiments/000/u"].shape[1], d["experiments/000/y"].shape[1]
n = int(sys.argv[3])
with h5py.File(sys.argv[2], "w") as f:
    f.attrs["format"], f.attrs["version"] = "locoid-model", 1
    f.attrs["implementation"], f.attrs["seconds"] = "zero", 0.0
    for name, shape in [("A", (n, n)), ("B", (n, m)), ("C", (p, n)), ("D", (p, m))]:
        f["model/" + name] = np.zeros(shape)
"""


def test_judge_and_a_command_template(tmp_path):
    script = tmp_path / "zero.py"
    script.write_text(ZERO_MODEL)
    command = f"{sys.executable} {script} {{dataset}} {{model}} {{order}}"
    results = locoid.suite.run({"boom": raises, "zero": command}, cases=CASES, judge="reference")
    assert results["verdict"]["status"] == "passed", results["verdict"]
    assert results["run"]["judged"] == ["reference"]
    assert sorted(results["summary"]["comparison_failures"]) == ["boom", "zero"]
    (zero,) = [i for i in results["run"]["implementations"] if i["name"] == "zero"]
    assert zero["command"] == command
    assert {r["end"] for r in runs(results, "zero")["runs"]} == {"completed"}


def test_bad_arguments():
    with pytest.raises(TypeError, match="expected a callable or a command template"):
        locoid.suite.run({"x": 3}, cases=CASES)
    with pytest.raises(locoid.DataError, match="built-in"):
        locoid.suite.run({"reference": reference}, cases=CASES)
    with pytest.raises(locoid.DataError, match="no case"):
        locoid.suite.run({"mine": reference}, cases="no-such-case/*")
