"""What every plot family shares: the Agg backend, one colour per implementation, small-multiple
grids with a bounded number of panels, the section record the HTML page shows, and saving.
"""

import math
import os
from dataclasses import dataclass

import matplotlib

matplotlib.use("Agg")  # no display: files only (and no Tk import, which is slow)
import matplotlib.pyplot as plt  # noqa: E402  (after use())
from matplotlib.ticker import LogFormatterSciNotation, LogLocator, NullLocator  # noqa: E402

from .atomic_file import atomic_write  # noqa: E402

# One figure per plot family, never one per run: a family with more panels shows the first
# MAX_PANELS and says so, which keeps a full-suite render to a few seconds.
MAX_PANELS = 32
DPI = 80

plt.rcParams.update(
    {
        "font.size": 8,
        "axes.titlesize": 8,
        "axes.labelsize": 8,
        "legend.fontsize": 7,
        "xtick.labelsize": 7,
        "ytick.labelsize": 7,
        "axes.grid": True,
        "grid.alpha": 0.3,
    }
)


@dataclass
class PlotSection:
    """One plot family on the page: a figure, or a one-line note when the run has no data for it."""

    anchor: str  # HTML id
    title: str
    shows: str  # one sentence: what the figure shows and how to read it
    image: str = None  # file name inside OUT, None when the section is not in this run
    note: str = ""  # e.g. that only the first MAX_PANELS cases are shown, or why it is absent
    table: tuple = None  # optional (header, rows) of plain values shown under the figure
    figures: tuple = ()  # more (caption, file name) images after `image`, one per entry
    html: str = ""  # markup the section builds itself (the 3D player), shown after the figures


def absent(anchor, title, shows, why):
    return PlotSection(anchor, title, shows, None, f"Not in this run: {why}.")


class ImplementationColors:
    """The same colour for an implementation in every figure (matplotlib's tab10 cycle)."""

    def __init__(self, results):
        # Every implementation of the run, also one that ran no case (its column says "not run").
        names = [c.name for c in results.summary.implementations]
        for case in results.cases:
            for name in [i.implementation for i in case.implementations] + [
                    n.implementation for n in case.not_run]:
                if name not in names:
                    names.append(name)
        cycle = plt.rcParams["axes.prop_cycle"].by_key()["color"]
        self._colors = {name: cycle[i % len(cycle)] for i, name in enumerate(names)}
        self.names = names

    def __call__(self, name):
        return self._colors.get(name, "black")


def implementations(results):
    """(case, implementation result) pairs, in file order."""
    for case in results.cases:
        for impl in case.implementations:
            yield case, impl


def first_runs(case, wanted):
    """(implementation name, run) of each implementation's first run for which wanted(run) holds:
    the representative runs a per-case panel shows."""
    picked = []
    for impl in case.implementations:
        run = next((run for run in impl.runs if wanted(run)), None)
        if run is not None:
            picked.append((impl.implementation, run))
    return picked


def mark_errored(ax, case, colors):
    """A legend entry "NAME: failed" ("NAME: failed (timed out)", ...) for each implementation whose case ended in an error
    (results.json `end`), so that a panel shows it as failed instead of leaving it out. Returns
    whether there was one (the panel then needs its legend)."""
    errored = [impl for impl in case.implementations if impl.end != "completed"]
    for impl in errored:
        how = "" if impl.end == "failed" else f" ({impl.end.replace('_', ' ')})"
        ax.plot([], [], "x", color=colors(impl.implementation),
                label=f"{impl.implementation}: failed{how}")
    return bool(errored)


def bounded(items, what):
    """The first MAX_PANELS items and a note when some were left out."""
    if len(items) <= MAX_PANELS:
        return items, ""
    return items[:MAX_PANELS], f"The first {MAX_PANELS} of {len(items)} {what} are shown."


@dataclass(frozen=True)
class Margins:
    """Space around and between the panels of a grid, in inches (room for labels and titles)."""

    left: float = 0.6
    right: float = 0.15
    bottom: float = 0.45
    top: float = 0.45
    between_x: float = 0.65
    between_y: float = 0.8


def panel_grid(count, columns, panel_width, panel_height, margins=Margins()):
    """A figure with `count` panels (axes of panel_width x panel_height inches) in rows of
    `columns`; unused cells are hidden. The margins are fixed rather than found by tight_layout,
    which would lay out every tick label of every panel once more (a third of the drawing time)."""
    columns = max(1, min(columns, count))
    rows = math.ceil(count / columns)
    width = margins.left + margins.right + columns * panel_width + (columns - 1) * margins.between_x
    height = margins.bottom + margins.top + rows * panel_height + (rows - 1) * margins.between_y
    fig, axes = plt.subplots(rows, columns, figsize=(width, height), squeeze=False)
    fig.subplots_adjust(
        left=margins.left / width,
        right=1 - margins.right / width,
        bottom=margins.bottom / height,
        top=1 - margins.top / height,
        wspace=margins.between_x / panel_width,
        hspace=margins.between_y / panel_height,
    )
    flat = [ax for row in axes for ax in row]
    for ax in flat[count:]:
        ax.set_visible(False)
    return fig, flat[:count]


def log_scale(ax, x=False, y=True):
    """Log axes with a few labelled major ticks and no minor ones (matplotlib's default minor ticks
    on log axes cost most of the drawing time of a grid of small panels). Call after plotting:
    data within two decades get ticks at 1, 2 and 5 times powers of ten, so that a short range
    still has labels."""
    for use, axis, set_scale, (low, high) in (
        (x, ax.xaxis, ax.set_xscale, ax.dataLim.intervalx),
        (y, ax.yaxis, ax.set_yscale, ax.dataLim.intervaly),
    ):
        if not use:
            continue
        set_scale("log")
        narrow = low > 0 and high / low < 100
        axis.set_major_locator(LogLocator(subs=(1.0, 2.0, 5.0) if narrow else (1.0,), numticks=6))
        # Label every major tick (by default a short range labels only some).
        inf = float("inf")
        axis.set_major_formatter(
            LogFormatterSciNotation(labelOnlyBase=False, minor_thresholds=(inf, inf))
        )
        axis.set_minor_locator(NullLocator())


IMAGE_PREFIX = "plot-"


def save_figure(fig, out_dir, name):
    """Writes `fig` as OUT/name (PNG; name starts with IMAGE_PREFIX) atomically; returns name."""
    assert name.startswith(IMAGE_PREFIX) and name.endswith(".png"), name
    try:
        with atomic_write(os.path.join(out_dir, name), "wb") as f:
            fig.savefig(f, format="png", dpi=DPI)
    finally:
        plt.close(fig)
    return name


def short_case_name(name, limit=38):
    """At most `limit` characters, cut in the middle: case names differ at both ends
    (stability/r0.98-0.999-snr10-N100-0 and ...-snr15-N100-1)."""
    if len(name) <= limit:
        return name
    head = (limit - 1) // 2
    return name[:head] + "\u2026" + name[len(name) - (limit - 1 - head):]


def locomotion(results, key):
    """(case, implementation result, plots.locomotion) for each result whose locomotion plot data
    has `key` (joint_curves, footskate or stick_figure)."""
    return [
        (case, impl, impl.plots.locomotion)
        for case, impl in implementations(results)
        if impl.plots.locomotion is not None and getattr(impl.plots.locomotion, key) is not None
    ]


def entry_title(case, impl, limit=38):
    return f"{short_case_name(case.name, limit)} ({impl.implementation})"
