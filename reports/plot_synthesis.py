"""The synthesized walks of the synthesis/* cases, from plots.synthesis (synthesis_records.py):
per walk a filmstrip from above and from the side (one skeleton every 0.3 s), the toes' height and
horizontal speed with stance shaded, and knee flexion; and one figure of cadence and step length
against speed, the walks beside the training captures."""

import math
import re

import matplotlib.pyplot as plt
import numpy as np

from .plot_common import PlotSection, absent, implementations, save_figure, short_case_name
from .plot_stick_figure import (IN_PLACE_M, draw_skeletons, drawn_parents, extent,
                                hide_still_joints, root_of, strip_coordinates)

ANCHOR, TITLE = "synthesis", "Synthesized walks"
SHOWS = (
    "Per synthesis case, implementation and walk: a filmstrip, one skeleton every 0.3 s (left "
    "limbs blue, right limbs red), from above (the walk's main direction across, its left up) and "
    "from the side (unrolled along the path: each skeleton seen from its right at the distance "
    "walked), "
    "to scale, wrapped into rows of 8 m; under it the toes' height above the floor and horizontal "
    "speed, each foot's stance shaded grey, and the knee flexion (0 = straight). Walks longer "
    "than 20 s show their first and last 10 s. The last figure puts every walk's cadence and "
    "step length at its commanded speed (colour per implementation) beside the training "
    "captures' (grey); the hollow marks are the step length that would carry the speed at the "
    "walk's cadence."
)
MAX_WALKS = 16  # figures; one per walk
ROW_M = 8.0  # metres of walking per filmstrip row
MAX_STRIP_ROWS = 4  # more rows: the first and last two are shown
WINDOW_S, LONG_WALK_S = 10.0, 20.0
STRIP_WIDTH_IN, SERIES_HEIGHT_IN = 8.5, 0.85
SIDES = {"left": "tab:blue", "right": "tab:red", None: "0.35"}
FEET = ("left", "right")


def side_of(name):
    """'left', 'right' or None from a joint name (left_knee, LeftUpLeg, LThigh, knee_l, ...)."""
    lowered = name.lower()
    for side, letter in (("left", "l"), ("right", "r")):
        if (side in lowered or re.match(rf"^{letter.upper()}[A-Z]", name)
                or re.match(rf"^{letter}[_.]", lowered) or re.search(rf"[_.]{letter}$", lowered)):
            return side
    return None


def walks(results):
    """Every walk record of plots.synthesis, in file order."""
    return [w for _, impl in implementations(results) for w in impl.plots.synthesis or ()]


def unrolled_side_view(strip, parents):
    """(along, up) per sample and joint: each skeleton in its own heading frame (the root's
    direction of travel at that sample), seen from its right, put at the distance its root has
    walked, so a curved path reads like a straight one. A walk in place is spaced out instead."""
    root = strip[:, root_of(parents), :][:, [0, 2]]
    steps = np.linalg.norm(np.diff(root, axis=0), axis=1)
    walked = np.concatenate([[0.0], np.cumsum(steps)])
    if walked[-1] < IN_PLACE_M:
        walked = 0.6 * np.arange(len(strip))
    heading = np.gradient(root, axis=0) if len(strip) > 1 else np.array([[1.0, 0.0]])
    heading = np.where(np.linalg.norm(heading, axis=1, keepdims=True) > 1e-6, heading, [1.0, 0.0])
    heading /= np.linalg.norm(heading, axis=1, keepdims=True)
    relative = strip[:, :, [0, 2]] - root[:, None, :]
    along = walked[:, None] + np.einsum("fjk,fk->fj", relative, heading)
    return along, strip[:, :, 1], walked


def strip_rows(walked):
    """Sample index ranges of the filmstrip's rows, and whether rows in the middle were left
    out: the walk cut into the fewest rows of equal length up to ROW_M, so no row is a short
    fragment; of more than MAX_STRIP_ROWS, the first and the last ones are kept."""
    distance = walked - walked[0]
    count = max(1, math.ceil(distance[-1] / ROW_M - 1e-9))
    row = np.minimum((distance / (distance[-1] / count if distance[-1] > 0 else 1.0)).astype(int),
                     count - 1)
    rows = [np.flatnonzero(row == r) for r in range(count)]
    rows = [r for r in rows if len(r)]
    if len(rows) <= MAX_STRIP_ROWS:
        return rows, False
    half = MAX_STRIP_ROWS // 2
    return rows[:half] + rows[-half:], True


def time_windows(duration):
    if duration <= LONG_WALK_S:
        return [(0.0, duration)]
    return [(0.0, WINDOW_S), (duration - WINDOW_S, duration)]


def _shade(ax, times, flags):
    ax.fill_between(times, 0, 1, where=flags, step="mid", color="0.85", lw=0,
                    transform=ax.get_xaxis_transform())


def _limits(values):
    """Y limits around the finite values, from 0 (heights and speeds are >= 0)."""
    finite = values[np.isfinite(values)]
    high = float(finite.max()) if finite.size else 1.0
    return min(0.0, float(finite.min()) if finite.size else 0.0), 1.08 * high if high > 0 else 1.0


SERIES_ROWS = 5  # two toe heights, two toe speeds, the knees


def _series_panels(fig, grid, walk):
    """Rows: each toe's height, each toe's speed, knee flexion; a column per time window."""
    times = walk.times_s
    windows = time_windows(times[-1])
    rows = [(f"{foot} toe height (m)", foot, walk.feet[foot].toe_height_m) for foot in FEET]
    rows += [(f"{foot} toe speed (m/s)", foot, walk.feet[foot].speed_m_s) for foot in FEET]
    rows.append(("knee flexion (deg)", None, None))
    first = {}
    for r, (label, foot, values) in enumerate(rows):
        for w, (start, end) in enumerate(windows):
            ax = fig.add_subplot(grid[r, w], sharex=first.get(w))
            first.setdefault(w, ax)
            keep = (times >= start - 1e-9) & (times <= end + 1e-9)
            if foot is None:
                for side in FEET:
                    ax.plot(times[keep], walk.knee_flexion_deg[side][keep], color=SIDES[side],
                            lw=0.9, label=side)
            else:
                ax.plot(times[keep], values[keep], color=SIDES[foot], lw=0.9)
                ax.set_ylim(*_limits(values[keep]))
                _shade(ax, times[keep], walk.feet[foot].stance[keep])
            ax.set_xlim(start, end)
            if w == 0:
                ax.set_ylabel(label, rotation=0, ha="right", va="center")
            if r == 0 and len(windows) > 1:
                ax.set_title("first 10 s" if w == 0 else "last 10 s")
            if r < len(rows) - 1:
                ax.tick_params(labelbottom=False)
                continue
            ax.set_xlabel("time (s)")
            if w == 0:
                ax.legend(loc="upper right", ncol=2)


def side_view_rows(strip, parents):
    """The unrolled side view (unrolled_side_view) cut into rows of ROW_M: [(along, up, sample
    indices)] per row, and whether rows in the middle were left out."""
    along, up, walked = unrolled_side_view(strip, parents)
    along, up = hide_still_joints(strip, along, up)
    rows, cut = strip_rows(walked)
    return [(along[r], up[r], r) for r in rows], cut


def row_height_in(ys):
    """A filmstrip row's height in inches: to the scale of ROW_M across STRIP_WIDTH_IN."""
    return max(0.6, np.ptp(extent(ys)) * STRIP_WIDTH_IN / ROW_M)


def draw_strip_row(ax, xs, ys, parents, colours, title, ylabel, xlabel):
    """One filmstrip row: the skeletons (samples x joints coordinates xs, ys) to scale, at least
    ROW_M across, so every row of every figure has the same metres per inch."""
    draw_skeletons(ax, xs, ys, parents, colours)
    low, high = extent(xs)
    ax.set_xlim(low, max(high, low + ROW_M))
    ax.set_ylim(*extent(ys))
    ax.set_aspect("equal", adjustable="datalim")
    ax.set_ylabel(ylabel)
    ax.set_xlabel(xlabel, labelpad=1)
    ax.set_title(title, loc="left")


def _filmstrip_axes(strip, parents, joint_names):
    """Per shown row: (top-view coordinates, side-view coordinates, sample indices)."""
    along_top, sideways, _, _ = strip_coordinates(strip, parents)
    along_side, up, walked = unrolled_side_view(strip, parents)
    along_top, sideways, along_side, up = hide_still_joints(strip, along_top, sideways,
                                                            along_side, up)
    rows, cut = strip_rows(walked)
    colours = [SIDES[side_of(name)] for name in joint_names]
    return [(along_top[r], sideways[r], along_side[r], up[r], r) for r in rows], cut, colours


def _walk_figure(walk, out_dir, number):
    parents = drawn_parents(walk.filmstrip, walk.parents)
    rows, cut, colours = _filmstrip_axes(walk.filmstrip, parents, walk.joint_names)
    heights = [row_height_in(ys) for _, top_y, _, side_y, _ in rows for ys in (top_y, side_y)]
    windows = len(time_windows(walk.times_s[-1]))
    left, right, top, bottom, gap, series_gap, block_gap = 1.6, 0.2, 0.8, 0.45, 0.45, 0.1, 0.6
    film_height = sum(heights) + gap * len(heights)
    series_height = SERIES_ROWS * (SERIES_HEIGHT_IN + series_gap)
    width = STRIP_WIDTH_IN + left + right
    height = film_height + block_gap + series_height + top + bottom
    fig = plt.figure(figsize=(width, height))
    outer = fig.add_gridspec(2, 1, height_ratios=[film_height, series_height],
                             hspace=block_gap / ((film_height + series_height) / 2),
                             left=left / width, right=1 - right / width, bottom=bottom / height,
                             top=1 - top / height)
    film = outer[0].subgridspec(len(heights), 1, height_ratios=heights,
                                hspace=gap / np.mean(heights))
    for i, (top_x, top_y, side_x, side_y, samples) in enumerate(rows):
        t0, t1 = samples[0] * walk.filmstrip_interval_s, samples[-1] * walk.filmstrip_interval_s
        for k, (xs, ys, view, ylabel, xlabel) in enumerate((
                (top_x, top_y, "from above", "to the left (m)", "along the walk (m)"),
                (side_x, side_y, "from the side", "height (m)", "distance walked (m)"))):
            draw_strip_row(fig.add_subplot(film[2 * i + k, 0]), xs, ys, parents, colours,
                           f"{view}, {t0:.1f}-{t1:.1f} s", ylabel, xlabel)
    series = outer[1].subgridspec(SERIES_ROWS, windows, hspace=series_gap / SERIES_HEIGHT_IN,
                                  wspace=0.08)
    _series_panels(fig, series, walk)
    gait = walk.gait
    fig.suptitle(f"{short_case_name(walk.case, 60)} ({walk.implementation}): {walk.label}; "
                 f"{walk.speed_m_s:.2f} m/s, cadence {_text(gait.cadence_steps_min, '.0f')} "
                 f"steps/min, step {_text(gait.step_length_m, '.2f')} m"
                 + ("; middle rows of the filmstrip left out" if cut else ""),
                 x=left / width, ha="left", fontsize=9)
    name = save_figure(fig, out_dir, f"plot-synthesis-{number:02d}.png")
    return f"{walk.case} ({walk.implementation}): {walk.label}", name


def _text(value, spec):
    return "n/a" if value is None else format(value, spec)


def _gait_figure(entries, colors, out_dir):
    fig, axes = plt.subplots(1, 2, figsize=(9.5, 3.6))
    fig.subplots_adjust(left=0.07, right=0.98, bottom=0.14, top=0.9, wspace=0.25)
    captures = {(p.name, p.speed_m_s): p for w in entries for p in w.captures}.values()
    for ax, key, label in ((axes[0], "cadence_steps_min", "cadence (steps/min)"),
                           (axes[1], "step_length_m", "step length (m)")):
        points = [(p.speed_m_s, getattr(p, key)) for p in captures if getattr(p, key) is not None]
        if points:
            ax.scatter(*zip(*points), color="0.6", s=14, label="captures")
        labelled, crowd = set(), {}
        for walk in entries:
            value = getattr(walk.gait, key)
            if value is None:
                continue
            # Walks on the same point (arcs and lines at one speed) get their labels stacked.
            spot = (round(walk.speed_m_s, 2), round(value, 3))
            crowd[spot] = crowd.get(spot, -1) + 1
            colour = colors(walk.implementation)
            ax.scatter(walk.speed_m_s, value, color=colour, s=22, zorder=3,
                       label=None if walk.implementation in labelled else walk.implementation)
            labelled.add(walk.implementation)
            ax.annotate(short_case_name(walk.label, 24), (walk.speed_m_s, value), fontsize=6,
                        xytext=(4, 2 - 8 * crowd[spot]), textcoords="offset points")
            if key == "step_length_m" and walk.gait.cadence_steps_min:
                carries = walk.speed_m_s * 60.0 / walk.gait.cadence_steps_min
                ax.plot([walk.speed_m_s] * 2, [value, carries], ":", color=colour, lw=0.8)
                ax.scatter(walk.speed_m_s, carries, s=22, facecolors="none", edgecolors=colour)
        ax.margins(x=0.2, y=0.12)  # room for the labels
        ax.set_xlabel("speed (m/s)")
        ax.set_ylabel(label)
        ax.legend(loc="best")
    axes[0].set_title("cadence against speed")
    axes[1].set_title("step length against speed (hollow: what carries the speed)")
    return "cadence and step length against speed", save_figure(fig, out_dir,
                                                                "plot-synthesis-gait.png")


def render(results, out_dir, colors):
    entries = walks(results)
    if not entries:
        return absent(ANCHOR, TITLE, SHOWS, "no implementation result has plots.synthesis")
    note = ""
    if len(entries) > MAX_WALKS:
        note = f"The first {MAX_WALKS} of {len(entries)} walks are shown."
    figures = [_walk_figure(w, out_dir, i) for i, w in enumerate(entries[:MAX_WALKS])]
    figures.append(_gait_figure(entries, colors, out_dir))
    return PlotSection(ANCHOR, TITLE, SHOWS, None, note, figures=tuple(figures))
