"""Loads and validates the results.json that `locoid suite` writes (schema in
docs/results_schema.md).

Every field the report reads is checked here and returned as a frozen dataclass record (Results,
Case, Implementation, Run, ...), so the plotting and HTML modules can trust what they get; the
parsed JSON given to validate() is never changed. A violation raises ResultsError, whose text is
one line in the style of locoid's own file errors: the file, the field (a JSON path such as
cases[3].implementations[0].runs[2].order), what was expected, what was found, and a hint. Fields
the report does not read are not kept, and every field that a later schema version added is
optional: a run without it simply has no data for the sections that use it (None).
"""

import copy
import json
import math
from dataclasses import dataclass, field

from .synthesis_records import parse_synthesis

SCHEMA_NAME = "locoid-suite-results"
# Version 1 is the first suite; version 2 added samples/snr_db/poles/stability per run and
# plots/stderr per implementation, all optional, so both are read by the same code.
# Version 3 added, all optional: per run end, status_source, seconds, seconds_source,
# wall_seconds, kept_dir, rerun_command; per implementation judged, end, errors.
# Version 4 added, all optional: per run singular_values_of, method and stage_seconds that may
# be null; per implementation verdict and not_comparable; per case verdict, not_run and
# measures; summary.not_run and summary.implementations (the four counts of each).
SUPPORTED_VERSIONS = (1, 2, 3, 4)
RUN_ENDS = ("completed", "failed", "timed_out", "internal_error")
VERDICTS = ("passed", "missed", "errored", "not_run")


class ResultsError(Exception):
    """Bad input: one line naming the file, the field, what was expected, what was found."""

    def __init__(self, file, field, expected, found, hint):
        where = f"{file}: {field}: " if field else f"{file}: "
        super().__init__(f"{where}expected {expected}, found {found} (hint: {hint})")


def _describe(value):
    """A short rendering of a wrong value for an error message."""
    if value is None:
        return "null"
    if isinstance(value, bool):
        return "true" if value else "false"
    if isinstance(value, list):
        return f"an array of {len(value)} items"
    if isinstance(value, dict):
        return f"an object with keys {sorted(value)[:5]}"
    text = json.dumps(value)
    return text if len(text) <= 60 else text[:57] + "..."


def _is_number(value):
    return isinstance(value, (int, float)) and not isinstance(value, bool)


class _Checker:
    """Type checks with the JSON path of each value, for the error messages."""

    def __init__(self, file):
        self.file = file

    def fail(self, path, expected, value, hint):
        raise ResultsError(self.file, path, expected, _describe(value), hint)

    def object(self, value, path, hint="the suite writes a JSON object here"):
        if not isinstance(value, dict):
            self.fail(path, "an object", value, hint)
        return value

    def array(self, value, path, hint="the suite writes a JSON array here"):
        if not isinstance(value, list):
            self.fail(path, "an array", value, hint)
        return value

    def string(self, value, path, hint="the suite writes a string here"):
        if not isinstance(value, str):
            self.fail(path, "a string", value, hint)
        return value

    def boolean(self, value, path, hint="the suite writes true or false here"):
        if not isinstance(value, bool):
            self.fail(path, "true or false", value, hint)
        return value

    def integer(self, value, path, minimum=None, hint="the suite writes an integer here"):
        if not isinstance(value, int) or isinstance(value, bool):
            self.fail(path, "an integer", value, hint)
        if minimum is not None and value < minimum:
            self.fail(path, f"an integer >= {minimum}", value, hint)
        return value

    def number(self, value, path, hint="the suite writes a number here"):
        if not _is_number(value) or not math.isfinite(value):
            self.fail(path, "a finite number", value, hint)
        return float(value)

    def number_or_null(self, value, path, hint="NaN and Inf are written as null"):
        """A number, or None for null (the suite's NaN, Inf or 'not computed')."""
        if value is None:
            return None
        if not _is_number(value):
            self.fail(path, "a number or null", value, hint)
        return float(value)

    def require(self, obj, key, path):
        if key not in obj:
            raise ResultsError(
                self.file,
                f"{path}.{key}" if path else key,
                "this field",
                "nothing",
                "the file is not a complete results.json of `locoid suite`",
            )
        return obj[key]

    def skeleton(self, value, path):
        """joint_names (strings) and parents (one index per joint, -1 for the root) of the
        object at path, as tuples."""
        names = self.array(self.require(value, "joint_names", path), f"{path}.joint_names")
        for i, name in enumerate(names):
            self.string(name, f"{path}.joint_names[{i}]")
        parents = self.array(self.require(value, "parents", path), f"{path}.parents")
        hint = "parents[j] is the index of joint j's parent, -1 for the root"
        if len(parents) != len(names) or not names:
            self.fail(f"{path}.parents", f"{len(names)} entries (one per joint name, at least 1)",
                      parents, hint)
        for j, parent in enumerate(parents):
            self.integer(parent, f"{path}.parents[{j}]", minimum=-1)
            if parent >= len(names) or parent == j:
                self.fail(f"{path}.parents[{j}]",
                          f"-1 or a joint index in [0, {len(names)}) other than {j}", parent, hint)
        return tuple(names), tuple(parents)

    def numbers(self, value, path, allow_null):
        self.array(value, path)
        check = self.number_or_null if allow_null else self.number
        return [check(v, f"{path}[{i}]") for i, v in enumerate(value)]


# The records the report reads. Optional fields are None when the file does not have them;
# number lists and points are tuples of floats (None for null); score maps keep the file's values.


@dataclass(frozen=True)
class Threshold:
    score: str
    min: float | None  # an absent bound is None
    max: float | None


@dataclass(frozen=True)
class StabilityRecord:
    """A run's stability step (docs/results_schema.md, runs[].stability)."""

    method: str
    rho_before: float | None
    rho_after: float | None
    fit_before: float | None
    fit_after: float | None
    iterations: int
    status: str


@dataclass(frozen=True)
class Run:
    label: str
    order: int | None = None
    block_rows: int | None = None
    status: str | None = None
    message: str | None = None
    singular_values: tuple | None = None
    stage_seconds: dict | None = None
    scores: dict | None = None
    samples: int | None = None
    snr_db: float | None = None  # math.inf for noise-free data (null in the file)
    poles_true: tuple | None = None  # ((re, im), ...)
    poles_estimated: tuple | None = None
    stability: StabilityRecord | None = None
    # Version 3: how the run ended, where status and time came from, a failed run's files.
    end: str = "completed"
    status_source: str | None = None
    seconds: float | None = None
    seconds_source: str | None = None
    wall_seconds: float | None = None
    kept_dir: str | None = None
    rerun_command: str | None = None
    # Version 4: what the singular values are of, and the method the implementation names.
    singular_values_of: str = "po-moesp"
    method: str = ""


@dataclass(frozen=True)
class JointCurve:
    joint: str
    component: str  # "x", "y", "z" (exp-map component) or "angle"
    captured_deg: tuple
    model_deg: tuple


@dataclass(frozen=True)
class FootRecord:
    model: float | None
    captured: float | None
    model_speed_cm_s: float | None
    captured_speed_cm_s: float | None


@dataclass(frozen=True)
class StickFigure:
    joint_names: tuple
    parents: tuple  # parents[j]: index of joint j's parent, -1 for the root
    frames: tuple  # per shown frame, per joint: (x, y, z)


@dataclass(frozen=True)
class Locomotion:
    frame_time_s: float | None = None
    joint_curves: tuple | None = None
    footskate: dict | None = None  # {"left" | "right": FootRecord}
    stick_figure: StickFigure | None = None


@dataclass(frozen=True)
class Plots:
    singular_values_published: tuple | None = None
    locomotion: Locomotion | None = None
    synthesis: tuple | None = None  # SynthesisWalk records (synthesis_records.py), file order


@dataclass(frozen=True)
class Implementation:
    implementation: str
    passed: bool
    message: str | None = None
    failures: tuple = ()
    seconds: float | None = None
    scores: dict = field(default_factory=dict)
    stderr: str | None = None
    runs: tuple = ()
    plots: Plots = Plots()
    judged: bool = True  # version 3: False for a comparison implementation
    end: str = "completed"
    errors: tuple = ()
    verdict: str = "passed"  # version 4 (older files: from passed and end)
    not_comparable: dict = field(default_factory=dict)  # score -> why it is not judged


@dataclass(frozen=True)
class NotRun:
    implementation: str
    judged: bool
    reason: str


@dataclass(frozen=True)
class Case:
    name: str
    group: str
    description: str
    passed: bool
    thresholds: tuple
    reported: tuple
    implementations: tuple
    verdict: str = "passed"  # the judged implementations' (version 4; older: from passed)
    not_run: tuple = ()  # NotRun records (version 4)
    measures: dict = field(default_factory=dict)  # score -> what it measures


@dataclass(frozen=True)
class VerdictCounts:
    name: str
    judged: bool
    passed: int
    missed: int
    errored: int
    not_run: int


@dataclass(frozen=True)
class Regression:
    case: str
    implementation: str
    score: str
    rule: str
    baseline: object = None  # the values as the file has them
    current: object = None


@dataclass(frozen=True)
class Baseline:
    file: str
    compared: int
    regressions: tuple
    notes: tuple


@dataclass(frozen=True)
class Summary:
    cases: int
    passed: int
    failed: int
    not_run: int = 0
    implementations: tuple = ()  # VerdictCounts, the run's order (version 4)


@dataclass(frozen=True)
class Results:
    schema: str
    schema_version: int
    generated_by: str | None
    machine: dict  # free-form key/value fields, shown as they are
    run: dict
    baseline: Baseline | None
    summary: Summary
    cases: tuple


def _check_points(c, value, path, dimension, what):
    """[[x, y(, z)], ...] (`dimension` numbers each) as a tuple of tuples of floats."""
    expected = "[re, im]" if dimension == 2 else "[x, y, z]"
    points = []
    for i, point in enumerate(c.array(value, path)):
        if not isinstance(point, list) or len(point) != dimension:
            c.fail(f"{path}[{i}]", expected, point, what)
        points.append(tuple(c.number(x, f"{path}[{i}][{k}]") for k, x in enumerate(point)))
    return tuple(points)


def _check_stability(c, value, path):
    c.object(value, path)
    numbers = {key: c.number_or_null(c.require(value, key, path), f"{path}.{key}")
               for key in ("rho_before", "rho_after", "fit_before", "fit_after")}
    return StabilityRecord(
        method=c.string(c.require(value, "method", path), f"{path}.method"),
        iterations=c.integer(value.get("iterations", 0), f"{path}.iterations", minimum=0),
        status=c.string(value.get("status", ""), f"{path}.status"),
        **numbers,
    )


# The run scores the page reads (the runs table, the Markov error against N).
RUN_SCORES_READ = ("markov_rel_error", "fit_percent_mean")


def _check_run(c, run, path):
    c.object(run, path)
    fields = {"label": c.string(c.require(run, "label", path), f"{path}.label")}
    for key in ("order", "block_rows"):
        if key in run:
            fields[key] = c.integer(run[key], f"{path}.{key}", minimum=0)
    for key in ("status", "message", "status_source", "seconds_source", "kept_dir",
                "rerun_command", "singular_values_of", "method"):
        if key in run:
            fields[key] = c.string(run[key], f"{path}.{key}")
    for key in ("seconds", "wall_seconds"):
        if key in run:
            fields[key] = c.number(run[key], f"{path}.{key}")
    fields["end"] = _check_end(c, run, path)
    if "singular_values" in run:
        fields["singular_values"] = tuple(
            c.numbers(run["singular_values"], f"{path}.singular_values", True))
    if "stage_seconds" in run:
        stages = c.object(run["stage_seconds"], f"{path}.stage_seconds")
        for stage, seconds in stages.items():
            c.number_or_null(seconds, f"{path}.stage_seconds.{stage}",
                             "null: the implementation does not report this stage")
        fields["stage_seconds"] = dict(stages)
    if run.get("scores") is not None:
        c.object(run["scores"], f"{path}.scores")
        for key in RUN_SCORES_READ:
            if key in run["scores"]:
                c.number_or_null(run["scores"][key], f"{path}.scores.{key}")
        fields["scores"] = dict(run["scores"])
    if "samples" in run:
        fields["samples"] = c.integer(run["samples"], f"{path}.samples", minimum=1)
    if "snr_db" in run:
        snr = c.number_or_null(run["snr_db"], f"{path}.snr_db", "null means no noise")
        fields["snr_db"] = math.inf if snr is None else snr
    for key in ("poles_true", "poles_estimated"):
        if key in run:
            fields[key] = _check_points(c, run[key], f"{path}.{key}", 2, "a pole is [re, im]")
    if "stability" in run:
        fields["stability"] = _check_stability(c, run["stability"], f"{path}.stability")
    return Run(**fields)


def _check_joint_curve(c, curve, path):
    c.object(curve, path)
    joint = c.string(c.require(curve, "joint", path), f"{path}.joint")
    component = c.string(c.require(curve, "component", path), f"{path}.component")
    if component not in ("x", "y", "z", "angle"):
        c.fail(f"{path}.component", '"x", "y", "z" or "angle"', component,
               "an exp-map component or the rotation angle")
    captured = c.numbers(c.require(curve, "captured_deg", path), f"{path}.captured_deg", False)
    model = c.numbers(c.require(curve, "model_deg", path), f"{path}.model_deg", False)
    if len(model) != len(captured) or not captured:
        c.fail(f"{path}.model_deg", f"{len(captured)} values (as captured_deg, at least 1)",
               model, "both curves are sampled on the same frames")
    return JointCurve(joint, component, tuple(captured), tuple(model))


def _check_footskate(c, value, path):
    c.object(value, path)
    feet = {}
    for foot in ("left", "right"):
        if foot not in value:
            continue
        record = c.object(value[foot], f"{path}.{foot}")
        feet[foot] = FootRecord(**{
            key: c.number_or_null(record.get(key), f"{path}.{foot}.{key}")
            for key in ("model", "captured", "model_speed_cm_s", "captured_speed_cm_s")})
    if not feet:
        c.fail(path, 'a "left" or "right" foot', value, "footskate is given per foot")
    return feet


def _check_stick_figure(c, value, path):
    c.object(value, path)
    names, parents = c.skeleton(value, path)
    frames = c.array(c.require(value, "frames", path), f"{path}.frames")
    if not frames:
        c.fail(f"{path}.frames", "at least one frame", frames, "about 8-12 frames of the walk")
    checked = []
    for f, frame in enumerate(frames):
        points = _check_points(c, frame, f"{path}.frames[{f}]", 3, "a joint position is [x, y, z]")
        if len(points) != len(names):
            c.fail(f"{path}.frames[{f}]", f"{len(names)} joint positions (one per joint name)",
                   frame, "each frame lists every joint, in the order of joint_names")
        checked.append(points)
    return StickFigure(names, parents, tuple(checked))


def _check_locomotion(c, value, path):
    c.object(value, path)
    fields = {}
    if "frame_time_s" in value:
        dt = c.number(value["frame_time_s"], f"{path}.frame_time_s")
        if dt <= 0:
            c.fail(f"{path}.frame_time_s", "a positive number", dt, "seconds per frame")
        fields["frame_time_s"] = dt
    if "joint_curves" in value:
        fields["joint_curves"] = tuple(
            _check_joint_curve(c, curve, f"{path}.joint_curves[{i}]")
            for i, curve in enumerate(c.array(value["joint_curves"], f"{path}.joint_curves")))
    if "footskate" in value:
        fields["footskate"] = _check_footskate(c, value["footskate"], f"{path}.footskate")
    if "stick_figure" in value:
        fields["stick_figure"] = _check_stick_figure(c, value["stick_figure"],
                                                     f"{path}.stick_figure")
    return Locomotion(**fields)


def _check_end(c, obj, path):
    """`end` (version 3): how a run or an implementation's case ended; "completed" when absent."""
    end = c.string(obj.get("end", "completed"), f"{path}.end")
    if end not in RUN_ENDS:
        c.fail(f"{path}.end", " or ".join(f'"{e}"' for e in RUN_ENDS), end,
               "how the run ended (docs/results_schema.md)")
    return end


def _check_plots(c, value, path, case, implementation):
    """The plots object at path; `case` and `implementation` are the names of the result it
    belongs to, which every walk record of plots.synthesis must repeat."""
    plots = c.object(value, path)
    fields = {}
    if "singular_values_published" in plots:
        fields["singular_values_published"] = tuple(c.numbers(
            plots["singular_values_published"], f"{path}.singular_values_published", True))
    if "locomotion" in plots:
        fields["locomotion"] = _check_locomotion(c, plots["locomotion"], f"{path}.locomotion")
    if "synthesis" in plots:
        fields["synthesis"] = parse_synthesis(c, plots["synthesis"], f"{path}.synthesis", case,
                                              implementation)
    return Plots(**fields)


def _check_implementation(c, impl, path, case):
    c.object(impl, path)
    fields = {
        "implementation": c.string(c.require(impl, "implementation", path),
                                   f"{path}.implementation"),
        "passed": c.boolean(c.require(impl, "passed", path), f"{path}.passed"),
        "judged": c.boolean(impl.get("judged", True), f"{path}.judged"),
        "end": _check_end(c, impl, path),
        "errors": tuple(c.string(line, f"{path}.errors[{i}]")
                        for i, line in enumerate(c.array(impl.get("errors", []), f"{path}.errors"))),
    }
    for key in ("message", "stderr"):
        if key in impl:
            fields[key] = c.string(impl[key], f"{path}.{key}")
    if "failures" in impl:
        fields["failures"] = tuple(
            c.string(line, f"{path}.failures[{i}]")
            for i, line in enumerate(c.array(impl["failures"], f"{path}.failures")))
    if "seconds" in impl:
        c.number(impl["seconds"], f"{path}.seconds")
        fields["seconds"] = impl["seconds"]
    scores = c.object(impl.get("scores", {}), f"{path}.scores")
    for name, value in scores.items():
        c.number_or_null(value, f"{path}.scores.{name}")
    fields["scores"] = dict(scores)
    fields["runs"] = tuple(_check_run(c, run, f"{path}.runs[{i}]")
                           for i, run in enumerate(c.array(impl.get("runs", []), f"{path}.runs")))
    fields["plots"] = _check_plots(c, impl.get("plots", {}), f"{path}.plots", case,
                                   fields["implementation"])
    fields["verdict"] = _check_verdict(
        c, impl, path, "passed" if fields["passed"]
        else "missed" if fields["end"] == "completed" else "errored")
    not_comparable = c.object(impl.get("not_comparable", {}), f"{path}.not_comparable")
    for score, why in not_comparable.items():
        c.string(why, f"{path}.not_comparable.{score}")
    fields["not_comparable"] = dict(not_comparable)
    return Implementation(**fields)


def _check_verdict(c, obj, path, default):
    """`verdict` (version 4), or `default` (what older files' passed and end say)."""
    verdict = c.string(obj.get("verdict", default), f"{path}.verdict")
    if verdict not in VERDICTS:
        c.fail(f"{path}.verdict", " or ".join(f'"{v}"' for v in VERDICTS), verdict,
               "passed, missed, errored or not run (docs/results_schema.md)")
    return verdict


def _check_not_run(c, value, path):
    c.object(value, path)
    return NotRun(
        implementation=c.string(c.require(value, "implementation", path), f"{path}.implementation"),
        judged=c.boolean(value.get("judged", True), f"{path}.judged"),
        reason=c.string(c.require(value, "reason", path), f"{path}.reason"))


def _check_threshold(c, t, path):
    c.object(t, path)
    return Threshold(
        score=c.string(c.require(t, "score", path), f"{path}.score"),
        **{bound: c.number_or_null(t.get(bound), f"{path}.{bound}", "an absent bound is null")
           for bound in ("min", "max")})


def _check_case(c, case, path):
    c.object(case, path)
    name = c.string(c.require(case, "name", path), f"{path}.name")
    group = c.string(case.get("group", ""), f"{path}.group")
    description = c.string(case.get("description", ""), f"{path}.description")
    passed = c.boolean(c.require(case, "passed", path), f"{path}.passed")
    thresholds = tuple(
        _check_threshold(c, t, f"{path}.thresholds[{i}]")
        for i, t in enumerate(c.array(case.get("thresholds", []), f"{path}.thresholds")))
    reported = tuple(c.string(name, f"{path}.reported[{i}]")
                     for i, name in enumerate(c.array(case.get("reported", []), f"{path}.reported")))
    impls = c.array(c.require(case, "implementations", path), f"{path}.implementations")
    implementations = tuple(_check_implementation(c, impl, f"{path}.implementations[{i}]", name)
                            for i, impl in enumerate(impls))
    verdict = _check_verdict(c, case, path, "passed" if passed else "missed")
    if (verdict == "passed") != passed:
        c.fail(f"{path}.verdict", f'"passed" exactly when passed is true ({passed})', verdict,
               "the file was edited; rerun `locoid suite`")
    not_run = tuple(_check_not_run(c, n, f"{path}.not_run[{i}]")
                    for i, n in enumerate(c.array(case.get("not_run", []), f"{path}.not_run")))
    measures = c.object(case.get("measures", {}), f"{path}.measures")
    for score, what in measures.items():
        c.string(what, f"{path}.measures.{score}")
    return Case(name, group, description, passed, thresholds, reported, implementations,
                verdict, not_run, dict(measures))


def _check_counts(c, summary):
    """summary.implementations (version 4): each implementation's four counts."""
    counts = []
    for i, entry in enumerate(c.array(summary.get("implementations", []),
                                      "summary.implementations")):
        path = f"summary.implementations[{i}]"
        c.object(entry, path)
        counts.append(VerdictCounts(
            name=c.string(c.require(entry, "name", path), f"{path}.name"),
            judged=c.boolean(c.require(entry, "judged", path), f"{path}.judged"),
            **{key: c.integer(c.require(entry, key, path), f"{path}.{key}", minimum=0)
               for key in ("passed", "missed", "errored", "not_run")}))
    return tuple(counts)


def _check_baseline(c, value):
    """The --baseline comparison (docs/results_schema.md, baseline), or None."""
    if value is None:
        return None
    c.object(value, "baseline")
    regressions = []
    for i, r in enumerate(c.array(value.get("regressions", []), "baseline.regressions")):
        path = f"baseline.regressions[{i}]"
        c.object(r, path)
        keys = {key: c.string(c.require(r, key, path), f"{path}.{key}")
                for key in ("case", "implementation", "score", "rule")}
        regressions.append(Regression(**keys, baseline=r.get("baseline"), current=r.get("current")))
    return Baseline(
        file=c.string(c.require(value, "file", "baseline"), "baseline.file"),
        compared=c.integer(value.get("compared", 0), "baseline.compared", minimum=0),
        regressions=tuple(regressions),
        notes=tuple(c.string(note, f"baseline.notes[{i}]")
                    for i, note in enumerate(c.array(value.get("notes", []), "baseline.notes"))))


def _check_run_info(c, run):
    c.object(run, "run")
    for i, impl in enumerate(c.array(run.get("implementations", []), "run.implementations")):
        c.object(impl, f"run.implementations[{i}]")
        path = f"run.implementations[{i}]"
        c.string(c.require(impl, "name", path), f"{path}.name")
        if impl.get("command") is not None:
            c.string(impl["command"], f"run.implementations[{i}].command")
    return copy.deepcopy(run)


def validate(results, file):
    """Checks a parsed results.json and returns it as a Results record; `results` itself is left
    as it was (the records copy what they keep)."""
    c = _Checker(file)
    c.object(results, "", "results.json is one JSON object")
    schema = c.require(results, "schema", "")
    if schema != SCHEMA_NAME:
        c.fail("schema", f'"{SCHEMA_NAME}"', schema,
               "render the results.json that `locoid suite -o OUT` writes")
    version = c.require(results, "schema_version", "")
    if type(version) is not int or version not in SUPPORTED_VERSIONS:  # not 2.0, not true
        c.fail("schema_version", " or ".join(str(v) for v in SUPPORTED_VERSIONS), version,
               "this renderer and the suite come from different versions of locoid; "
               "render with reports/render_report.py of the same checkout")
    machine = copy.deepcopy(c.object(results.get("machine", {}), "machine"))
    run = _check_run_info(c, results.get("run", {}))
    baseline = _check_baseline(c, results.get("baseline"))
    summary = c.object(c.require(results, "summary", ""), "summary")
    counts = Summary(**{key: c.integer(c.require(summary, key, "summary"), f"summary.{key}",
                                       minimum=0)
                        for key in ("cases", "passed", "failed")},
                     not_run=c.integer(summary.get("not_run", 0), "summary.not_run", minimum=0),
                     implementations=_check_counts(c, summary))
    cases = tuple(_check_case(c, case, f"cases[{i}]")
                  for i, case in enumerate(c.array(c.require(results, "cases", ""), "cases")))
    # The page shows the summary beside the tables: they must tell the same story.
    if counts.cases != len(cases):
        c.fail("summary.cases", f"{len(cases)} (the length of cases)", counts.cases,
               "the file was edited or cut short; rerun `locoid suite`")
    passed = sum(1 for case in cases if case.verdict == "passed")
    not_run = sum(1 for case in cases if case.verdict == "not_run")
    failed = len(cases) - passed - not_run
    if (counts.passed, counts.failed, counts.not_run) != (passed, failed, not_run):
        c.fail("summary.passed", f"{passed} passed, {failed} failed and {not_run} not run "
               "(as the cases say)", f"{counts.passed}, {counts.failed} and {counts.not_run}",
               "the file was edited; rerun `locoid suite`")
    generated_by = results.get("generated_by", "")
    return Results(schema, version, generated_by, machine, run, baseline, counts, cases)


class _NonJsonConstant(ValueError):
    pass


def _reject_constant(name):
    # Python's json accepts NaN and Infinity, JSON does not; the suite writes null for them.
    raise _NonJsonConstant(name)


def load_results(path):
    """Reads and validates results.json at `path` into a Results record; raises ResultsError (one
    line) on bad input."""
    try:
        with open(path, "rb") as f:
            raw = f.read()
    except FileNotFoundError:
        raise ResultsError(path, "", "a results.json file", "no such file",
                           "run `locoid suite -o OUT` first, then render OUT") from None
    except IsADirectoryError:
        raise ResultsError(path, "", "a results.json file", "a directory",
                           "pass the suite's output directory OUT, not OUT/results.json/") from None
    except OSError as e:
        raise ResultsError(path, "", "a readable file", e.strerror or str(e),
                           "check the file's permissions") from None
    try:
        results = json.loads(raw.decode("utf-8"), parse_constant=_reject_constant)
    except UnicodeDecodeError as e:
        raise ResultsError(path, "", "UTF-8 JSON text",
                           f"a byte that is not UTF-8 at offset {e.start}",
                           "results.json is written by `locoid suite`; the file may be corrupt"
                           ) from None
    except json.JSONDecodeError as e:
        raise ResultsError(path, f"line {e.lineno} column {e.colno}", "JSON",
                           f"invalid JSON ({e.msg.lower()})",
                           "the file is truncated or not a results.json; rerun `locoid suite`"
                           ) from None
    except _NonJsonConstant as e:
        raise ResultsError(path, "", "JSON numbers", str(e),
                           "NaN and Infinity are not JSON; the suite writes null for them"
                           ) from None
    return validate(results, path)
