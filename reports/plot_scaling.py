"""Benchmark: identify()'s time and peak memory against the number of samples N, log-log, from
the N sweep of benchmarks/scaling_benchmark.cpp (a Google Benchmark JSON file, e.g. the committed
reports/bench/<host>-<date>-nsweep.json), given to the renderer with --bench FILE."""

import json

import numpy as np

from .plot_common import Margins, PlotSection, absent, panel_grid, save_figure
from .results_loader import ResultsError

ANCHOR, TITLE = "scaling", "Benchmark: time and memory against N"
SHOWS = (
    "Default identify() (n = 10, m = 3, p = 24, s = 20, 30 dB, 10 experiments of N / 10 samples) "
    "on data made chunk by chunk as they are read, never held in memory. Left: wall time of one "
    "identification, with and without the time spent making the samples (what reading a file "
    "would cost instead), and a dashed line proportional to N through the largest N (linear time "
    "runs parallel to it). Right: peak resident memory of the process and what identify() added "
    "to it, against the size of the data it read (dotted), which the chunked reading never holds."
)
PREFIX = "BM_identify_scaling/"
SECONDS = {"ns": 1e-9, "us": 1e-6, "ms": 1e-3, "s": 1.0}


def _points(bench_path):
    """[(N, seconds, source seconds, peak_rss_MiB, peak_extra_MiB, bytes_read)] of the sweep,
    sorted by N."""
    try:
        with open(bench_path, encoding="utf-8") as f:
            data = json.load(f)
    except (OSError, ValueError) as e:
        raise ResultsError(bench_path, "", "a Google Benchmark JSON file", f"{e}",
                           "locoid_benchmarks --benchmark_out=FILE --benchmark_out_format=json")
    points = []
    for b in data.get("benchmarks", []):
        if not b.get("name", "").startswith(PREFIX) or b.get("run_type") == "aggregate":
            continue
        try:
            points.append((b["samples"], b["real_time"] * SECONDS[b["time_unit"]], b["source_s"],
                           b["peak_rss_MiB"], b["peak_extra_MiB"], b["bytes_read"]))
        except KeyError as e:
            raise ResultsError(bench_path, b["name"], f"the counter {e}", "none",
                               "the file must come from benchmarks/scaling_benchmark.cpp")
    return sorted(points)


def render(bench_path, out_dir):
    if bench_path is None:
        return absent(ANCHOR, TITLE, SHOWS, "no benchmark file given (render_report.py OUT "
                      "--bench reports/bench/...-nsweep.json)")
    points = _points(bench_path)
    if not points:
        return absent(ANCHOR, TITLE, SHOWS, f"{bench_path} holds no {PREFIX} benchmark")
    N, seconds, source, rss, extra, read = (np.array(c, dtype=float) for c in zip(*points))
    fig, (time_ax, memory_ax) = panel_grid(2, 2, 3.2, 2.4, Margins(left=0.7, between_x=0.8))
    time_ax.loglog(N, seconds, "o-", label="identify() and making the samples")
    time_ax.loglog(N, seconds - source, "s-", label="identify() alone")
    time_ax.loglog(N, seconds[-1] * N / N[-1], "k--", lw=0.8, label="proportional to N")
    time_ax.set(xlabel="samples N", ylabel="wall time (s)", title="time")
    memory_ax.loglog(N, rss, "o-", label="peak RSS")
    memory_ax.loglog(N, np.maximum(extra, 1e-3), "s-", label="peak above the start")
    memory_ax.loglog(N, N * 27 * 8 / 2**20, "k:", lw=0.8, label="the data (not held)")
    memory_ax.set(xlabel="samples N", ylabel="MiB", title="peak memory")
    for ax in (time_ax, memory_ax):
        ax.legend(loc="upper left")
    image = save_figure(fig, out_dir, "plot-scaling.png")
    header = ("N", "wall time (s)", "making the samples (s)", "peak RSS (MiB)",
              "peak above start (MiB)", "MB read")
    rows = [(int(n), s, m, r, e, b / 1e6) for n, s, m, r, e, b in points]
    return PlotSection(ANCHOR, TITLE, SHOWS, image, note=f"From {bench_path}.",
                       table=(header, rows))
