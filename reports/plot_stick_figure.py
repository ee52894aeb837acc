"""A stick-figure strip of a synthesized walk, seen from above and from the side, from
plots.locomotion.stick_figure (world positions in metres, Y up, a few frames over the walk)."""

import matplotlib.pyplot as plt
import numpy as np
from matplotlib.collections import LineCollection

from .plot_common import PlotSection, absent, entry_title, locomotion, save_figure

ANCHOR, TITLE = "stick-figure", "Stick figures of a synthesized walk"
SHOWS = (
    "Per locomotion case and implementation, the skeleton of the synthesized walk at a few frames "
    "spread over it, early frames dark and late frames light: from above (top strip; walking "
    "direction across, the walker's left up) and from the side (bottom strip; walking "
    "direction across, height up), in metres, to scale."
)
MAX_ROWS = 3
IN_PLACE_M = 0.2  # a root travelling less than this is a walk in place: frames are spaced apart


def root_of(parents):
    """The root the figure is placed by: the first joint without a parent that has children."""
    parents = list(parents)
    roots = [j for j, p in enumerate(parents) if p == -1]
    with_children = [j for j in roots if j in parents]
    return (with_children or roots or [0])[0]


def drawn_parents(frames, parents):
    """parents, except that a moving joint below a joint that never moves (Bandai's joint_Root
    stays at the origin while the hips walk away: a translation, not a bone) becomes a root, so
    no line is drawn from the origin to the walker and the figure is placed by the hips."""
    points = np.asarray(frames, dtype=float)  # F x J x 3
    moving = np.ptp(points, axis=0).max(axis=1) > 1e-9
    return [-1 if p >= 0 and not moving[p] and moving[j] else p for j, p in enumerate(parents)]


def hide_still_joints(frames, *coordinates):
    """The coordinates (frames x joints each) with NaN for the joints that never move while
    others do (Bandai's joint_Root at the origin, cut off by drawn_parents): drawn as a dot, they
    stretched every window's axes back to the origin."""
    points = np.asarray(frames, dtype=float)  # F x J x 3
    moving = np.ptp(points, axis=0).max(axis=1) > 1e-9
    if not moving.any():
        return coordinates
    return tuple(np.where(moving[None, :], c, np.nan) for c in coordinates)


def strip_coordinates(frames, parents):
    """frames x joints x 3 -> (along, sideways, up) per point, and whether frames were spaced.

    'along' is the root's main horizontal direction of travel (the principal axis of its x-z
    positions), so a walk in any direction reads left to right; 'sideways' is to its left."""
    points = np.asarray(frames, dtype=float)  # F x J x 3, Y up
    root = root_of(parents)
    path = points[:, root, :][:, [0, 2]]
    travel = path - path[0]
    direction = np.array([1.0, 0.0])
    if len(path) > 1 and np.linalg.norm(travel, axis=1).max() >= IN_PLACE_M:
        _, _, vt = np.linalg.svd(travel - travel.mean(axis=0))
        direction = vt[0] if vt[0] @ (travel[-1]) >= 0 else -vt[0]
    # The walker's left (Y up, right-handed: heading x up = right), so that from above, walking
    # left to right, its left is up the page as seen from above (not mirrored as from below).
    side = np.array([direction[1], -direction[0]])
    horizontal = points[:, :, [0, 2]] - path[0]
    along = horizontal @ direction
    sideways = horizontal @ side
    up = points[:, :, 1]
    spaced = np.abs(along[:, root] - along[0, root]).max() < IN_PLACE_M
    if spaced:
        span = max(1e-3, float(np.ptp(along, axis=1).max()), float(np.ptp(up, axis=1).max()) * 0.4)
        along = along + 1.3 * span * np.arange(len(points))[:, None]
    return along, sideways, up, spaced


def draw_skeletons(ax, xs, ys, parents, joint_colours=None):
    """Draws one skeleton per frame (xs, ys: frames x joints), bones as one LineCollection: each
    frame in its own shade (early dark, late light), or every bone in the colour of its joint
    when joint_colours (one per joint) is given."""
    shades = plt.cm.viridis(np.linspace(0.0, 0.85, len(xs)))
    bones = [(joint, parent) for joint, parent in enumerate(parents) if parent >= 0]
    segments = [[(xs[f, p], ys[f, p]), (xs[f, j], ys[f, j])]
                for f in range(len(xs)) for j, p in bones]
    if joint_colours is None:
        colours = [shades[f] for f in range(len(xs)) for _ in bones]
        dots = np.repeat(shades, len(parents), axis=0)
    else:
        colours = [joint_colours[j] for _ in range(len(xs)) for j, _ in bones]
        dots = list(joint_colours) * len(xs)
    ax.add_collection(LineCollection(segments, colors=colours, linewidths=1.4, capstyle="round"))
    ax.scatter(xs.ravel(), ys.ravel(), s=2.0, c=dots, linewidths=0)


def extent(values, pad=0.05, minimum=0.3):
    low, high = float(np.nanmin(values)) - pad, float(np.nanmax(values)) + pad
    if high - low < minimum:
        middle = (low + high) / 2
        low, high = middle - minimum / 2, middle + minimum / 2
    return low, high


def _panel_heights(along, sideways, up):
    """Axes heights (inches) that draw both views to the same scale as the strip's width, within
    [MIN_HEIGHT_IN, MAX_HEIGHT_IN]; outside that range the aspect is kept by widening the limits."""
    x_low, x_high = extent(along)
    scale = STRIP_WIDTH_IN / (x_high - x_low)
    heights = []
    for values in (sideways, up):
        low, high = extent(values)
        heights.append(min(MAX_HEIGHT_IN, max(MIN_HEIGHT_IN, (high - low) * scale)))
    return heights


STRIP_WIDTH_IN, MIN_HEIGHT_IN, MAX_HEIGHT_IN = 8.5, 0.9, 4.5


def render(results, out_dir, colors):
    entries = locomotion(results, "stick_figure")
    if not entries:
        return absent(ANCHOR, TITLE, SHOWS,
                      "no implementation result has plots.locomotion.stick_figure")
    note = ""
    if len(entries) > MAX_ROWS:
        note = f"The first {MAX_ROWS} of {len(entries)} locomotion results are shown."
        entries = entries[:MAX_ROWS]
    strips = [(case, impl, drawn_parents(loco.stick_figure.frames, loco.stick_figure.parents),
               strip_coordinates(loco.stick_figure.frames,
                                 drawn_parents(loco.stick_figure.frames, loco.stick_figure.parents)))
              for case, impl, loco in entries]
    heights = [h for *_, (along, sideways, up, _) in strips
               for h in _panel_heights(along, sideways, up)]
    between, top, bottom, left, right = 0.6, 0.3, 0.45, 0.7, 0.2  # inches: titles, labels
    width = STRIP_WIDTH_IN + left + right
    height = sum(heights) + between * (len(heights) - 1) + top + bottom
    fig, axes = plt.subplots(
        len(heights), 1, squeeze=False, gridspec_kw={"height_ratios": heights},
        figsize=(width, height),
    )
    fig.subplots_adjust(left=left / width, right=1 - right / width, bottom=bottom / height,
                        top=1 - top / height, hspace=between / (sum(heights) / len(heights)))
    for row, (case, impl, parents, (along, sideways, up, spaced)) in enumerate(strips):
        top, profile = axes[2 * row][0], axes[2 * row + 1][0]
        draw_skeletons(top, along, sideways, parents)
        draw_skeletons(profile, along, up, parents)
        for ax, vertical in ((top, sideways), (profile, up)):
            ax.set_xlim(*extent(along))
            ax.set_ylim(*extent(vertical))
            ax.set_aspect("equal", adjustable="datalim")
        where = " (a walk in place: frames spaced apart)" if spaced else ""
        top.set_title(f"{entry_title(case, impl, 60)}: from above, {len(along)} frames{where}")
        profile.set_title("from the side")
        top.set_ylabel("sideways (m)")
        profile.set_ylabel("height (m)")
        profile.set_xlabel("along the walk (m)")
    image = save_figure(fig, out_dir, "plot-stick-figure.png")
    return PlotSection(ANCHOR, TITLE, SHOWS, image, note)
