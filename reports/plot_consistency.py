"""Markov error against the number of samples N, log-log, with a -1/2 slope reference: one panel
per case whose runs sweep N (runs carrying "samples" with at least two distinct values)."""

import math
from collections import defaultdict

import numpy as np

from .plot_common import (
    PlotSection,
    absent,
    bounded,
    log_scale,
    mark_errored,
    panel_grid,
    save_figure,
    short_case_name,
)

ANCHOR, TITLE = "consistency", "Markov error against N"
SHOWS = (
    "Per case that sweeps the record length N, the relative Markov-parameter error of every run "
    "(dots) and its geometric mean per N (line), log-log, one colour per implementation; the "
    "dashed grey line has slope -1/2, the rate of a consistent estimator under white noise."
)


def _sweep(impl):
    """{N: [markov_rel_error, ...]} over the runs with samples and a finite positive error."""
    by_n = defaultdict(list)
    for run in impl.runs:
        error = (run.scores or {}).get("markov_rel_error")
        if run.samples is not None and isinstance(error, (int, float)) and error > 0:
            by_n[run.samples].append(float(error))
    return by_n


def _sweeping_cases(results):
    panels = []
    for case in results.cases:
        sweeps = [(impl.implementation, s) for impl in case.implementations
                  if len(s := _sweep(impl)) >= 2]
        if sweeps:
            panels.append((case, sweeps))
    return panels


def render(results, out_dir, colors):
    panels = _sweeping_cases(results)
    if not panels:
        return absent(ANCHOR, TITLE, SHOWS,
                      'no case has runs with "samples" at two or more N and a Markov error')
    panels, note = bounded(panels, "cases")
    fig, axes = panel_grid(len(panels), 3, 3.0, 2.1)
    for ax, (case, sweeps) in zip(axes, panels):
        anchor = None
        for name, by_n in sweeps:
            ns = sorted(by_n)
            for n in ns:
                ax.plot([n] * len(by_n[n]), by_n[n], ".", color=colors(name), alpha=0.5, ms=4)
            mean = [math.exp(np.mean(np.log(by_n[n]))) for n in ns]
            slope = np.polyfit(np.log10(ns), np.log10(mean), 1)[0]
            ax.plot(ns, mean, "o-", color=colors(name), ms=4, lw=1.2,
                      label=f"{name} (fitted slope {slope:.2f})")
            anchor = anchor or (ns, mean[0])
        ns, start = anchor
        reference = [start * math.sqrt(ns[0] / n) for n in ns]
        ax.plot(ns, reference, "--", color="0.5", lw=1, label="slope -1/2")
        mark_errored(ax, case, colors)
        log_scale(ax, x=True)
        ax.set_title(short_case_name(case.name, 48))
        ax.set_xlabel("N (samples per experiment)")
        ax.set_ylabel("Markov relative error")
        ax.legend(loc="lower left")
    image = save_figure(fig, out_dir, "plot-consistency.png")
    return PlotSection(ANCHOR, TITLE, SHOWS, image, note)
