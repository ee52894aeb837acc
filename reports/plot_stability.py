"""The stability methods' loss of fit and spectral radius before/after, per method, over the cases
that compare methods: those whose runs carry "stability" records (StabilityReport of
reference/ident/stability.hpp) of at least two methods. (Every identification reports its
stability step; a case that ran one method only says nothing about the methods.)"""

from collections import defaultdict

import numpy as np

from .plot_common import PlotSection, absent, implementations, panel_grid, save_figure

ANCHOR, TITLE = "stability", "Stability methods: loss of fit and spectral radius"
SHOWS = (
    "Left: per stability method, how much the relative output error ||y - y_sim|| / ||y|| grew "
    "when A was made stable (fit_after - fit_before, in percent of ||y||; 0 when A was already "
    "stable), one dot per case and implementation, the bar is the median. Right: the spectral "
    "radius of the least-squares A (open circle) and of the returned A (filled), joined per run; "
    "a stable model ends below the dashed line rho = 1. The table sums each method up."
)


def _by_method(results):
    """{method: [(implementation, stability record), ...]} in order of first appearance."""
    methods = defaultdict(list)
    for case, impl in implementations(results):
        records = [run.stability for run in impl.runs if run.stability is not None]
        if len({s.method for s in records}) >= 2:
            for s in records:
                methods[s.method].append((impl.implementation, s))
    return methods


def _offsets(names, width=0.5):
    """A horizontal offset per implementation, so their dots sit side by side in a category."""
    unique = list(dict.fromkeys(names))
    if len(unique) == 1:
        return {unique[0]: 0.0}
    return {name: width * (i / (len(unique) - 1) - 0.5) for i, name in enumerate(unique)}


def render(results, out_dir, colors):
    methods = _by_method(results)
    if not methods:
        return absent(ANCHOR, TITLE, SHOWS,
                      'no case has runs with "stability" records of two or more methods')
    offsets = _offsets([name for records in methods.values() for name, _ in records])
    fig, (loss_ax, rho_ax) = panel_grid(2, 2, 4.0, 2.4)
    labelled = set()
    for x, (method, records) in enumerate(methods.items()):
        losses = []
        for name, s in records:
            dx = offsets[name]
            label = None if name in labelled else name
            labelled.add(name)
            if s.fit_before is not None and s.fit_after is not None:
                loss = 100 * (s.fit_after - s.fit_before)
                losses.append(loss)
                loss_ax.plot(x + dx, loss, "o", color=colors(name), ms=4, alpha=0.8, label=label)
            if s.rho_before is not None and s.rho_after is not None:
                rho_ax.plot([x + dx - 0.08, x + dx + 0.08], [s.rho_before, s.rho_after],
                            "-", color=colors(name), lw=0.8, alpha=0.7)
                rho_ax.plot(x + dx - 0.08, s.rho_before, "o", mfc="none", mec=colors(name), ms=4)
                failed = s.status == "failed"
                rho_ax.plot(x + dx + 0.08, s.rho_after, "X" if failed else "o",
                            color="red" if failed else colors(name), ms=6 if failed else 4)
        if losses:
            loss_ax.hlines(np.median(losses), x - 0.35, x + 0.35, color="black", lw=1.5)
    for ax in (loss_ax, rho_ax):
        ax.set_xticks(range(len(methods)), list(methods))
        ax.set_xlim(-0.6, len(methods) - 0.4)
        ax.set_xlabel("stability method")
    loss_ax.axhline(0, color="0.5", lw=0.8)
    loss_ax.set_ylabel("loss of fit (percent of ||y||)")
    loss_ax.set_title("loss of fit: fit_after - fit_before")
    loss_ax.legend(loc="upper left")
    rho_ax.axhline(1, color="0.4", ls="--", lw=1)
    rho_ax.set_ylabel("spectral radius rho(A)")
    rho_ax.set_title("rho before (open) and after (filled; red X: the step failed)")
    image = save_figure(fig, out_dir, "plot-stability.png")
    return PlotSection(ANCHOR, TITLE, SHOWS, image, table=_summary(methods))


def _summary(methods):
    """Per method: runs, median and largest loss of fit, how many ended stable, iterations."""
    header = ("method", "runs", "median loss of fit (%)", "largest loss of fit (%)",
              "stable after (rho < 1)", "failed", "median iterations")
    rows = []
    for method, records in methods.items():
        stability = [s for _, s in records]
        losses = [100 * (s.fit_after - s.fit_before) for s in stability
                  if s.fit_before is not None and s.fit_after is not None]
        stable = sum(1 for s in stability if s.rho_after is not None and s.rho_after < 1)
        rows.append((
            method,
            len(stability),
            float(np.median(losses)) if losses else None,
            max(losses) if losses else None,
            f"{stable} of {len(stability)}",
            sum(1 for s in stability if s.status == "failed"),
            float(np.median([s.iterations for s in stability])),
        ))
    return header, rows
