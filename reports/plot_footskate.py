"""Footskate per foot, the synthesized walk (model) against the capture, from
plots.locomotion.footskate of each locomotion result."""

import numpy as np

from .plot_common import (
    Margins,
    PlotSection,
    absent,
    bounded,
    locomotion,
    panel_grid,
    save_figure,
    short_case_name,
)

ANCHOR, TITLE = "footskate", "Footskate per foot: model against capture"
SHOWS = (
    "Per locomotion case and implementation, for each foot (metrics/footskate.hpp): the skating "
    "ratio, the share of frame steps in which the foot is in contact with the floor and still "
    "slides faster than the skate threshold (left), and its mean horizontal speed over its "
    "contact steps in cm/s (right), for the walk synthesized by the identified model (colour) "
    "beside the captured walk (grey). Lower is better; the capture shows the level the "
    "measurement reaches on real motion."
)
FEET = ("left", "right")
QUANTITIES = (("model", "captured", "skating ratio"),
              ("model_speed_cm_s", "captured_speed_cm_s", "contact speed (cm/s)"))


def render(results, out_dir, colors):
    entries = locomotion(results, "footskate")
    if not entries:
        return absent(ANCHOR, TITLE, SHOWS,
                      "no implementation result has plots.locomotion.footskate")
    entries, note = bounded(entries, "locomotion results")
    groups = [(case, impl, foot, loco.footskate[foot])
              for case, impl, loco in entries for foot in FEET if foot in loco.footskate]
    fig, axes = panel_grid(2, 2, max(2.6, 1.0 * len(groups)), 2.2, Margins(bottom=0.75, top=0.2))
    x = np.arange(len(groups))
    for ax, (model_key, captured_key, ylabel) in zip(axes, QUANTITIES):
        labelled = set()
        for i, (case, impl, foot, record) in enumerate(groups):
            bars = ((-0.18, model_key, colors(impl.implementation), "model"),
                    (0.18, captured_key, "0.6", "captured"))
            for dx, key, colour, label in bars:
                value = getattr(record, key)
                if value is None:
                    ax.text(i + dx, 0, "n/a", ha="center", va="bottom", fontsize=6)
                else:
                    ax.bar(i + dx, value, 0.34, color=colour,
                           label=None if label in labelled else label)
                    labelled.add(label)
        ax.set_xticks(x, [f"{foot}\n{short_case_name(case.name, 18)}\n{impl.implementation}"
                          for case, impl, foot, _ in groups], fontsize=6)
        ax.set_ylabel(ylabel)
        ax.legend(loc="upper right")
    return PlotSection(ANCHOR, TITLE, SHOWS, save_figure(fig, out_dir, "plot-footskate.png"), note)
