"""Singular values (log scale) with the chosen order marked: one panel per case, showing each
implementation's first run that reports singular values."""

import math

from .plot_common import (
    PlotSection,
    absent,
    bounded,
    first_runs,
    log_scale,
    mark_errored,
    panel_grid,
    save_figure,
    short_case_name,
)

ANCHOR, TITLE = "singular-values", "Singular values and the chosen order"
SHOWS = (
    "Per case, the singular values sigma_i that the order was read from (log scale), for each "
    "implementation's first run; the dashed line sits between sigma_n and sigma_n+1, where n is "
    "the order that run chose. A clear drop at the line is a well-determined order. For real "
    "data with published results (DaISy), the published singular values are dotted. Those of "
    "another matrix than PO-MOESP's (a model file's singular_values_of) are dashed and labelled."
)


def _has_singular_values(run):
    return any(v is not None and v > 0 for v in run.singular_values or ())


def _published(case):
    """Published singular values of a real-data case (plots.singular_values_published), if any."""
    for impl in case.implementations:
        values = impl.plots.singular_values_published
        if values:
            return [v if v is not None and v > 0 else math.nan for v in values]
    return None


def render(results, out_dir, colors):
    panels = [(case, picked) for case in results.cases
              if (picked := first_runs(case, _has_singular_values))]
    if not panels:
        return absent(ANCHOR, TITLE, SHOWS, "no run reports singular values")
    panels, note = bounded(panels, "cases")
    fig, axes = panel_grid(len(panels), 4, 2.6, 1.7)
    for ax, (case, picked) in zip(axes, panels):
        for name, run in picked:
            values = [v if v is not None and v > 0 else math.nan for v in run.singular_values]
            index = range(1, len(values) + 1)
            # Singular values of another matrix (singular_values_of) are another quantity: their
            # line is dashed and its label says what they are of.
            other = run.singular_values_of != "po-moesp"
            ax.plot(index, values, "o--" if other else "o-", ms=3, lw=1, color=colors(name),
                    label=f"{name} ({run.singular_values_of})" if other else name)
            if (run.order or 0) > 0:
                ax.axvline(run.order + 0.5, ls="--", lw=1, color=colors(name))
        published = _published(case)
        if published:
            ax.plot(range(1, len(published) + 1), published, "k:", lw=1.2, label="published")
        errored = mark_errored(ax, case, colors)
        log_scale(ax)
        orders = ", ".join(f"{name} n={'?' if run.order is None else run.order}" for name, run in picked)
        label = picked[0][1].label
        label = f" [{label}]" if label else ""
        ax.set_title(f"{short_case_name(case.name)}{label}\n{orders}")
        ax.set_xlabel("i")
        ax.set_ylabel("sigma_i")
        if len(picked) > 1 or published or errored:
            ax.legend(loc="upper right")
    image = save_figure(fig, out_dir, "plot-singular-values.png")
    return PlotSection(ANCHOR, TITLE, SHOWS, image, note)
