"""Time per identification stage: stacked bars per case and implementation, summed over the runs'
stage_seconds, in seconds on a log axis (the built-ins' milliseconds beside a foreign command's
seconds) and as a share of the implementation's time on the case; every row is drawn."""

import numpy as np

from .plot_common import (
    Margins,
    PlotSection,
    absent,
    implementations,
    panel_grid,
    save_figure,
    short_case_name,
)

ANCHOR, TITLE = "stages", "Time per stage"
SHOWS = (
    "Per case and implementation, the seconds spent in each stage of identification (Hankel "
    "matrices, R factor, SVD, A and C, B and D, x0, stability), summed over the case's runs; "
    "'rest' is the implementation's time on the case outside those stages (scoring, file I/O, "
    "an external process). A stage an implementation does not report (null) is left out, not "
    "drawn as 0; one that reports none has only 'rest'. Left in seconds on a log axis, right as a "
    "share of the total."
)
STAGES = ("hankel", "rfactor", "svd", "ac", "bd", "x0", "stability")
# The log axis starts here: a microsecond is below any stage the suite times.
LOG_FLOOR_S = 1e-6


def _bars(results):
    """[(label, {stage: seconds}, rest)] for each case and implementation with timing."""
    bars = []
    for case, impl in implementations(results):
        timed = [run.stage_seconds for run in impl.runs if run.stage_seconds is not None]
        if not timed and impl.seconds is None:
            continue
        names = list(STAGES) + sorted({k for t in timed for k in t} - set(STAGES) - {"total"})
        stages = {name: sum(t.get(name) or 0.0 for t in timed) for name in names
                  if any(t.get(name) is not None for t in timed)}
        rest = max(0.0, (impl.seconds or 0.0) - sum(stages.values()))
        label = f"{short_case_name(case.name, 34)} | {impl.implementation}"
        bars.append((label, stages, rest))
    return bars


def render(results, out_dir, colors):
    bars = _bars(results)
    if not bars:
        return absent(ANCHOR, TITLE, SHOWS,
                      "no implementation result reports seconds or stage_seconds")
    names = list(dict.fromkeys(name for _, stages, _ in bars for name in stages)) + ["rest"]
    seconds = np.array(
        [[stages.get(n, 0.0) for n in names[:-1]] + [rest] for _, stages, rest in bars]
    )
    totals = seconds.sum(axis=1, keepdims=True)
    shares = np.divide(seconds, totals, out=np.zeros_like(seconds), where=totals > 0)
    # Room on the left for "case | implementation" and on the right for the legend.
    margins = Margins(left=2.5, right=1.0, top=0.15, between_x=0.15)
    fig, (abs_ax, share_ax) = panel_grid(2, 2, 3.8, 0.3 + 0.17 * len(bars), margins)
    y = np.arange(len(bars))
    palette = [f"C{i}" for i in range(len(names) - 1)] + ["0.8"]
    for ax, values, start in ((abs_ax, seconds, LOG_FLOOR_S), (share_ax, 100 * shares, 0.0)):
        left = np.full(len(bars), start)
        for k, name in enumerate(names):
            ax.barh(y, values[:, k], left=left, color=palette[k % len(palette)], height=0.8,
                    label=name)
            left += values[:, k]
        ax.set_ylim(len(bars) - 0.5, -0.5)
        ax.grid(axis="y", visible=False)
    abs_ax.set_yticks(y, [label for label, _, _ in bars], fontsize=6)
    share_ax.set_yticks(y, [""] * len(bars))
    abs_ax.set_xscale("log")
    abs_ax.set_xlim(LOG_FLOOR_S, max(10 * LOG_FLOOR_S, 2 * float(totals.max())))
    abs_ax.set_xlabel("seconds (log)")
    share_ax.set_xlabel("percent of the total")
    share_ax.set_xlim(0, 100)
    share_ax.legend(loc="lower left", bbox_to_anchor=(1.0, 0.0), ncol=1)
    return PlotSection(ANCHOR, TITLE, SHOWS, save_figure(fig, out_dir, "plot-stages.png"))
