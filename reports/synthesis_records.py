"""plots.synthesis of results.json (docs/results_schema.md, "plots.synthesis") as typed records.

results_loader calls parse_synthesis() for each implementation result's plots.synthesis, with
its checker (results_loader._Checker: one-line errors naming the file and the JSON path); the
walks become the field Plots.synthesis of that result's record. The records are new and frozen
and the input is not changed. Per-frame series become read-only float arrays with NaN for null
(a gap in the plots).
"""

import os
from dataclasses import dataclass

import numpy as np

FEET = ("left", "right")


@dataclass(frozen=True)
class Foot:
    toe_height_m: np.ndarray  # per frame, m above the floor
    speed_m_s: np.ndarray  # per frame, horizontal toe speed
    stance: np.ndarray  # per frame, bool


@dataclass(frozen=True)
class GaitPoint:
    speed_m_s: float
    cadence_steps_min: float | None  # None when not measured
    step_length_m: float | None  # None when not measured
    name: str = ""


@dataclass(frozen=True)
class SynthesisWalk:
    case: str
    implementation: str
    label: str
    speed_m_s: float
    frame_time_s: float
    bvh: str  # as written: relative to the folder of results.json
    captured_bvh: str | None  # relative likewise, None when absent
    bvh_file: str  # bvh resolved against the folder of the results.json read
    captured_bvh_file: str | None  # likewise, None when absent
    joint_names: tuple
    parents: tuple  # parent index per joint, -1 for the root
    filmstrip_interval_s: float
    filmstrip: np.ndarray  # samples x joints x 3, metres, Y up
    feet: dict  # "left"/"right" -> Foot
    knee_flexion_deg: dict  # "left"/"right" -> per-frame array
    gait: GaitPoint  # this walk's cadence and step length at speed_m_s
    captures: tuple  # GaitPoint per training capture

    @property
    def frames(self):
        return len(self.knee_flexion_deg["left"])

    @property
    def times_s(self):
        return np.arange(self.frames) * self.frame_time_s


def _positive(c, value, path, what):
    number = c.number(value, path)
    if number <= 0:
        c.fail(path, "a positive number", number, what)
    return number


def _frozen(array):
    """`array`, read-only: the records are frozen down to their numbers."""
    array.setflags(write=False)
    return array


def _series(c, value, path, frames):
    values = c.numbers(value, path, True)
    if len(values) != frames:
        c.fail(path, f"{frames} values (one per frame, as knee_flexion_deg.left)", value,
               "every per-frame series has one value per BVH frame")
    return _frozen(np.array([np.nan if v is None else v for v in values], dtype=float))


def _filmstrip(c, value, path, joints):
    c.object(value, path)
    interval = _positive(c, c.require(value, "interval_s", path), f"{path}.interval_s",
                         "seconds between the filmstrip's samples (0.3)")
    frames = c.array(c.require(value, "frames", path), f"{path}.frames")
    if not frames:
        c.fail(f"{path}.frames", "at least one sample", frames, "one sample every interval_s")
    strip = np.empty((len(frames), joints, 3))
    for f, frame in enumerate(frames):
        if not isinstance(frame, list) or len(frame) != joints:
            c.fail(f"{path}.frames[{f}]", f"{joints} joint positions (one per joint name)",
                   frame, "each sample lists every joint, in the order of skeleton.joint_names")
        for j, point in enumerate(frame):
            where = f"{path}.frames[{f}][{j}]"
            if not isinstance(point, list) or len(point) != 3:
                c.fail(where, "[x, y, z]", point, "a joint position in metres, Y up")
            strip[f, j] = [c.number(x, f"{where}[{k}]") for k, x in enumerate(point)]
    return interval, _frozen(strip)


def _gait_point(c, value, path, need_speed):
    c.object(value, path)
    speed = None
    if need_speed:
        speed = _positive(c, c.require(value, "speed_m_s", path), f"{path}.speed_m_s",
                          "the capture's mean horizontal pelvis speed, m/s")
    name = c.string(value.get("name", ""), f"{path}.name")
    return GaitPoint(
        speed,
        c.number_or_null(c.require(value, "cadence_steps_min", path), f"{path}.cadence_steps_min"),
        c.number_or_null(c.require(value, "step_length_m", path), f"{path}.step_length_m"),
        name,
    )


def _relative_path(c, value, path):
    text = c.string(value, path)
    if not text or text.startswith("/"):
        c.fail(path, "a path relative to the folder of results.json", value,
               "the report is copied with its results.json; absolute paths would break it")
    return text


def _walk(c, value, path, case, implementation):
    c.object(value, path)
    for key, expected in (("case", case), ("implementation", implementation)):
        found = c.string(c.require(value, key, path), f"{path}.{key}")
        if found != expected:
            c.fail(f"{path}.{key}", f'"{expected}" (the enclosing {key})', found,
                   "a walk record sits under the case and implementation that made it")
    skeleton = c.object(c.require(value, "skeleton", path), f"{path}.skeleton")
    names, parents = c.skeleton(skeleton, f"{path}.skeleton")
    interval, strip = _filmstrip(c, c.require(value, "filmstrip", path), f"{path}.filmstrip",
                                 len(names))
    knees = c.object(c.require(value, "knee_flexion_deg", path), f"{path}.knee_flexion_deg")
    frames = len(c.array(c.require(knees, "left", f"{path}.knee_flexion_deg"),
                         f"{path}.knee_flexion_deg.left"))
    if frames < 2:
        c.fail(f"{path}.knee_flexion_deg.left", "at least 2 frames", knees["left"],
               "one value per BVH frame")
    knee = {side: _series(c, c.require(knees, side, f"{path}.knee_flexion_deg"),
                          f"{path}.knee_flexion_deg.{side}", frames) for side in FEET}
    feet_value = c.object(c.require(value, "feet", path), f"{path}.feet")
    feet = {}
    for foot in FEET:
        where = f"{path}.feet.{foot}"
        record = c.object(c.require(feet_value, foot, f"{path}.feet"), where)
        stance = c.array(c.require(record, "stance", where), f"{where}.stance")
        if len(stance) != frames:
            c.fail(f"{where}.stance", f"{frames} flags (one per frame)", stance,
                   "every per-frame series has one value per BVH frame")
        for f, flag in enumerate(stance):
            c.boolean(flag, f"{where}.stance[{f}]")
        feet[foot] = Foot(_series(c, c.require(record, "toe_height_m", where),
                                  f"{where}.toe_height_m", frames),
                          _series(c, c.require(record, "speed_m_s", where),
                                  f"{where}.speed_m_s", frames),
                          _frozen(np.array(stance, dtype=bool)))
    speed = _positive(c, c.require(value, "speed_m_s", path), f"{path}.speed_m_s",
                      "the commanded path speed, m/s")
    gait = _gait_point(c, c.require(value, "gait", path), f"{path}.gait", False)
    captures = c.array(value.get("captures", []), f"{path}.captures")
    captured_bvh = value.get("captured_bvh")
    if captured_bvh is not None:
        captured_bvh = _relative_path(c, captured_bvh, f"{path}.captured_bvh")
    bvh = _relative_path(c, c.require(value, "bvh", path), f"{path}.bvh")
    base = os.path.dirname(os.path.abspath(c.file))
    return SynthesisWalk(
        case=case,
        implementation=implementation,
        label=c.string(c.require(value, "label", path), f"{path}.label"),
        speed_m_s=speed,
        frame_time_s=_positive(c, c.require(value, "frame_time_s", path), f"{path}.frame_time_s",
                               "seconds per frame"),
        bvh=bvh,
        captured_bvh=captured_bvh,
        bvh_file=os.path.join(base, bvh),
        captured_bvh_file=None if captured_bvh is None else os.path.join(base, captured_bvh),
        joint_names=names,
        parents=parents,
        filmstrip_interval_s=interval,
        filmstrip=strip,
        feet=feet,
        knee_flexion_deg=knee,
        gait=GaitPoint(speed, gait.cadence_steps_min, gait.step_length_m),
        captures=tuple(_gait_point(c, p, f"{path}.captures[{i}]", True)
                       for i, p in enumerate(captures)),
    )


def parse_synthesis(c, value, path, case, implementation):
    """The walk records of plots.synthesis at `path` (a list), checked with checker `c`, as a
    tuple of SynthesisWalk."""
    walks = tuple(_walk(c, w, f"{path}[{i}]", case, implementation)
                  for i, w in enumerate(c.array(value, path)))
    labels = [w.label for w in walks]
    for i, label in enumerate(labels):
        if label in labels[:i]:
            c.fail(f"{path}[{i}].label", "a label unique within the case", label,
                   "each walk of a case is told apart by its label")
    return walks
