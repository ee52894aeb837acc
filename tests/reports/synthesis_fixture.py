"""plots.synthesis walk records (docs/results_schema.md) of an analytic stick walker, for the
report tests: no committed data, no locoid needed.

The walker swings each thigh sinusoidally and bends the knee in swing; its pelvis follows a line
or a circular arc at the given speed. Its cadence follows speed (95 + 15 v steps/min) and its
step length carries the speed, so the plots have a known shape: toes low and flagged in stance,
knee flexion between 0 and about 60 deg, the walk's gait point on the captures' trend.
"""

import math

import numpy as np

JOINTS = (
    ("pelvis", -1), ("left_hip", 0), ("left_knee", 1), ("left_ankle", 2), ("left_toe", 3),
    ("right_hip", 0), ("right_knee", 5), ("right_ankle", 6), ("right_toe", 7),
    ("spine", 0), ("neck", 9), ("head", 10),
    ("left_shoulder", 10), ("left_elbow", 12), ("left_wrist", 13),
    ("right_shoulder", 10), ("right_elbow", 15), ("right_wrist", 16),
)
THIGH_M, SHANK_M, PELVIS_M = 0.42, 0.42, 0.93
STANCE_SHARE = 0.6  # of each leg's stride


def cadence(speed):
    return 95.0 + 15.0 * speed


def _path(kind, distance):
    """Pelvis x, z and heading (rad, from +x towards +z) after `distance` metres: a line along
    +x or an arc of radius 2 m turning right (towards +z)."""
    if kind == "line":
        return distance, 0.0 * distance, 0.0 * distance
    radius = 2.0
    heading = distance / radius
    return radius * np.sin(heading), radius * (1 - np.cos(heading)), heading


def _leg(phase):
    """Thigh angle from vertical (rad, forward positive) and knee flexion (rad) at a leg's stride
    phase in [0, 1): stance for the first STANCE_SHARE, the knee bent in swing."""
    thigh = math.radians(22) * np.cos(2 * np.pi * phase)
    swing = np.clip((phase - STANCE_SHARE) / (1 - STANCE_SHARE), 0, 1)
    knee = math.radians(60) * np.sin(np.pi * swing) + math.radians(5)
    return thigh, knee


def walk_record(case, implementation, label, speed, kind="line", seconds=4.0, fps=30.0,
                bvh="walk.bvh", captured_bvh=None):
    dt = 1.0 / fps
    t = np.arange(int(round(seconds * fps)) + 1) * dt
    stride_s = 2 * 60.0 / cadence(speed)
    x, z, heading = _path(kind, speed * t)
    forward = np.stack([np.cos(heading), np.sin(heading)], axis=1)
    # To the walker's left: Y up, right-handed, so heading x up points to its right.
    side = np.stack([forward[:, 1], -forward[:, 0]], axis=1)
    positions = np.zeros((len(t), len(JOINTS), 3))

    def place(joint, ahead, up, left):
        positions[:, joint, 0] = x + ahead * forward[:, 0] + left * side[:, 0]
        positions[:, joint, 2] = z + ahead * forward[:, 1] + left * side[:, 1]
        positions[:, joint, 1] = up

    pelvis_up = PELVIS_M + 0.02 * np.cos(4 * np.pi * t / stride_s)
    place(0, 0.0, pelvis_up, 0.0)
    knees = {}
    for foot, first, offset, lateral in (("left", 1, 0.0, 0.09), ("right", 5, 0.5, -0.09)):
        thigh, knee = _leg((t / stride_s + offset) % 1.0)
        knees[foot] = np.degrees(knee)
        knee_ahead, knee_up = THIGH_M * np.sin(thigh), pelvis_up - THIGH_M * np.cos(thigh)
        ankle_ahead = knee_ahead + SHANK_M * np.sin(thigh - knee)
        ankle_up = knee_up - SHANK_M * np.cos(thigh - knee)
        for joint, ahead, up in ((first, 0.0, pelvis_up), (first + 1, knee_ahead, knee_up),
                                 (first + 2, ankle_ahead, ankle_up),
                                 (first + 3, ankle_ahead + 0.14, ankle_up - 0.06)):
            place(joint, ahead, up, lateral)
    for joint, up, left in ((9, 0.25, 0.0), (10, 0.55, 0.0), (11, 0.75, 0.0), (12, 0.5, 0.18),
                            (13, 0.22, 0.2), (14, -0.02, 0.2), (15, 0.5, -0.18),
                            (16, 0.22, -0.2), (17, -0.02, -0.2)):
        place(joint, 0.0, pelvis_up + up, left)
    positions[:, :, 1] -= positions[:, [4, 8], 1].min()  # the lowest toe touches the floor
    feet = {}
    for foot, toe in (("left", 4), ("right", 8)):
        horizontal = positions[:, toe, [0, 2]]
        speed_m_s = np.linalg.norm(np.gradient(horizontal, dt, axis=0), axis=1)
        phase = (t / stride_s + (0.0 if foot == "left" else 0.5)) % 1.0
        feet[foot] = {"toe_height_m": positions[:, toe, 1].tolist(),
                      "speed_m_s": speed_m_s.tolist(),
                      "stance": [bool(p < STANCE_SHARE) for p in phase]}
    step = 0.3
    samples = [int(round(k * step / dt)) for k in range(int(seconds / step + 1e-9) + 1)]
    captures = [{"name": f"capture_{i:02d}", "speed_m_s": v, "cadence_steps_min": cadence(v) + d,
                 "step_length_m": v * 60.0 / (cadence(v) + d)}
                for i, (v, d) in enumerate(((0.9, -2.0), (1.05, 3.0), (1.2, -1.0), (1.35, 2.0)))]
    return {
        "case": case, "implementation": implementation, "label": label, "speed_m_s": speed,
        "frame_time_s": dt, "bvh": bvh, "captured_bvh": captured_bvh,
        "skeleton": {"joint_names": [n for n, _ in JOINTS], "parents": [p for _, p in JOINTS]},
        "filmstrip": {"interval_s": step,
                      "frames": [positions[f].round(4).tolist() for f in samples]},
        "feet": feet,
        "knee_flexion_deg": {foot: knees[foot].tolist() for foot in knees},
        "gait": {"cadence_steps_min": cadence(speed), "step_length_m": speed * 60 / cadence(speed)},
        "captures": captures,
    }


def synthesis_case(name, walks, implementation="reference"):
    """A passed results.json case holding `walks` (walk_record keyword dicts) in plots.synthesis."""
    return {
        "name": name, "group": "synthesis", "description": "walks synthesized along paths",
        "passed": True, "implementations": [{
            "implementation": implementation, "passed": True, "message": "", "scores": {},
            "plots": {"synthesis": [walk_record(name, implementation, **w) for w in walks]},
        }],
    }


def add_cases(results, cases):
    """results.json (a dict) with `cases` appended and its summary counted again."""
    results["cases"] += cases
    passed = sum(1 for c in results["cases"] if c["passed"])
    results["summary"] = {"cases": len(results["cases"]), "passed": passed,
                          "failed": len(results["cases"]) - passed}
    return results
