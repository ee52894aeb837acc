"""The validation suite from Python: locoid.suite.run is `locoid suite` with Python functions
as implementations under test, run in this process (docs/python.md, docs/suite.md)."""

import json
import os
import signal
import tempfile
import threading

from locoid import _locoid
from locoid.errors import TimeLimitExceeded


def _limited(function, seconds):
    """`function` stopped by SIGALRM after `seconds` (in the main thread only: elsewhere the
    suite fails the run when it returns late). Code in C extensions is stopped when it returns."""

    def call(experiments, order, block_rows):
        if threading.current_thread() is not threading.main_thread():
            return function(experiments, order, block_rows)

        def expire(signum, frame):
            raise TimeLimitExceeded(f"stopped at the limit of {seconds:g} s per run")

        previous = signal.signal(signal.SIGALRM, expire)
        signal.setitimer(signal.ITIMER_REAL, seconds)
        try:
            return function(experiments, order, block_rows)
        finally:
            signal.setitimer(signal.ITIMER_REAL, 0)
            signal.signal(signal.SIGALRM, previous)

    return call


def _names(value):
    if value is None:
        return []
    if isinstance(value, str):
        return [name for name in value.split(",") if name]
    return [str(name) for name in value]


def run(implementations=None, cases="", quick=False, out=None, judge=None, baseline=None,
        impl_timeout=60.0, data=None, no_data=False, keep_failed=None):
    """Runs the suite and returns its results.json document (docs/results_schema.md) as a dict,
    with one more key, "verdict": {"status": "passed" | "failed" | "internal_error",
    "message": ...}, what `locoid suite`'s exit status says.

    implementations: {"name": callable or command template}. A callable gets
    (experiments, order, block_rows): experiments a list of (u, y) arrays (N, m) and (N, p),
    order the order asked for or None (its own choice), block_rows s; it returns a locoid.Model
    or anything with A, B, C, D (and optionally x0, one per experiment, singular_values, status,
    message) as attributes or keys. It runs in this process, timed around the call; an exception
    fails that run with its message; a run longer than impl_timeout seconds fails as timed out.
    A string is a command template as for `--impl NAME=CMD`.
    cases: a glob on the case names ("" all); judge: names (list or comma-separated) whose
    verdicts decide, by default the implementations given here, else "reference"; out: the
    output directory (default: a temporary one, removed afterwards); the rest as the flags."""
    functions, commands = {}, []
    for name, implementation in (implementations or {}).items():
        if isinstance(implementation, str):
            commands.append(f"{name}={implementation}")
        elif callable(implementation):
            functions[name] = _limited(implementation, float(impl_timeout))
        else:
            raise TypeError(f"suite.run(): implementation '{name}': expected a callable or a "
                            f"command template (str), got {type(implementation).__name__}")
    with tempfile.TemporaryDirectory(prefix="locoid-suite-") as scratch:
        directory = os.fspath(out) if out is not None else scratch
        verdict, message = _locoid.suite_run(
            functions, commands, cases or "", bool(quick), directory, _names(judge),
            os.fspath(baseline) if baseline else "", float(impl_timeout),
            os.fspath(data) if data else "", bool(no_data),
            os.fspath(keep_failed) if keep_failed else "")
        with open(os.path.join(directory, "results.json"), encoding="utf-8") as f:
            results = json.load(f)
    if out is None and message:
        message += " (out=None: that directory is removed; pass out=DIR to keep it)"
    results["verdict"] = {"status": verdict, "message": message}
    return results
