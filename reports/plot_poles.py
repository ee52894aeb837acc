"""Poles, true against estimated, on the unit circle: one panel per case, each implementation's
first run that carries both poles_true and poles_estimated."""

import numpy as np

from .plot_common import (
    PlotSection,
    absent,
    bounded,
    first_runs,
    mark_errored,
    panel_grid,
    save_figure,
    short_case_name,
)

ANCHOR, TITLE = "poles", "Poles: true against estimated"
SHOWS = (
    "Per case, the eigenvalues of the true A (black circles) and of each implementation's "
    "identified A (crosses, one colour per implementation) in the complex plane, with the unit "
    "circle; a cross inside its circle is a recovered pole, a cross outside the unit circle an "
    "unstable model."
)


def _has_poles(run):
    return bool(run.poles_true) and bool(run.poles_estimated)


def render(results, out_dir, colors):
    panels = [(case, picked) for case in results.cases
              if (picked := first_runs(case, _has_poles))]
    if not panels:
        return absent(ANCHOR, TITLE, SHOWS, "no run carries both poles_true and poles_estimated")
    panels, note = bounded(panels, "cases")
    fig, axes = panel_grid(len(panels), 5, 1.9, 1.9)
    circle = np.exp(1j * np.linspace(0, 2 * np.pi, 241))
    for ax, (case, picked) in zip(axes, panels):
        ax.plot(circle.real, circle.imag, color="0.6", lw=0.8)
        true = np.array(picked[0][1].poles_true)
        ax.plot(true[:, 0], true[:, 1], "o", mfc="none", mec="black", ms=7, label="true")
        extent = max(1.05, 1.05 * float(np.max(np.hypot(true[:, 0], true[:, 1]))))
        for name, run in picked:
            estimated = np.array(run.poles_estimated)
            ax.plot(estimated[:, 0], estimated[:, 1], "x", color=colors(name), ms=5, label=name)
            extent = max(extent, 1.05 * float(np.max(np.hypot(estimated[:, 0], estimated[:, 1]))))
        if mark_errored(ax, case, colors) and ax is not axes[0]:
            ax.legend(loc="lower left")
        ax.set_xlim(-extent, extent)
        ax.set_ylim(-extent, extent)
        ax.set_aspect("equal")
        label = picked[0][1].label
        ax.set_title(f"{short_case_name(case.name, 30)}\n{'[' + label + ']' if label else ''}")
        ax.set_xlabel("Re")
        ax.set_ylabel("Im")
    axes[0].legend(loc="lower left")
    return PlotSection(ANCHOR, TITLE, SHOWS, save_figure(fig, out_dir, "plot-poles.png"), note)
