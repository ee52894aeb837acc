#!/usr/bin/python3
"""Renders OUT/index.html (and its plot images beside it) from OUT/results.json of `locoid suite`.

    /usr/bin/python3 reports/render_report.py OUT [--results FILE]
    /usr/bin/python3 -m reports.render_report OUT [--results FILE]     # from the repository top

The page is static: inline CSS, no network; the images are PNG files in OUT, and the only
scripts are the 3D player's, copied to OUT/player/. Bad input
(a missing file, not JSON, another schema, a field of the wrong type) ends with one line
`render_report: error: FILE: FIELD: expected ..., found ... (hint: ...)` on stderr and exit code 1;
no index.html is written then. Nothing is printed on success. See reports/README.md for what each
section shows.
"""

import argparse
import os
import sys

if __name__ == "__main__" and not __package__:
    # Run as a file (`/usr/bin/python3 reports/render_report.py OUT`, as `locoid suite` does):
    # Python put reports/ itself first on the path; put the repository top there instead, so the
    # modules import as the package `reports`, as they do under `python3 -m reports.render_report`.
    sys.path[0] = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
    __package__ = "reports"
    import reports  # noqa: F401  (the package must be imported before its relative imports)

from . import html_page
from . import plot_common
from . import plot_consistency
from . import plot_footskate
from . import plot_joint_curves
from . import plot_poles
from . import plot_scaling
from . import plot_singular_values
from . import plot_stability
from . import plot_stages
from . import plot_stick_figure
from . import plot_synthesis
from . import synthesis_player
from .atomic_file import atomic_write
from .results_loader import ResultsError, load_results

# The plot families, in page order.
PLOT_FAMILIES = (
    plot_singular_values,
    plot_poles,
    plot_consistency,
    plot_stability,
    plot_joint_curves,
    plot_footskate,
    plot_stick_figure,
    plot_synthesis,
    synthesis_player,
    plot_stages,
)


def render(out_dir, results_path, bench_path=None):
    """Loads results_path, writes the images and OUT/index.html; returns the page's path. The
    benchmark section (plot_scaling) draws bench_path, a locoid_benchmarks JSON file, if given."""
    results = load_results(results_path)
    colors = plot_common.ImplementationColors(results)
    sections = [family.render(results, out_dir, colors) for family in PLOT_FAMILIES]
    sections.append(plot_scaling.render(bench_path, out_dir))
    index = os.path.join(out_dir, "index.html")
    with atomic_write(index) as f:
        f.write(html_page.page(results, sections, colors.names))
    images = {s.image for s in sections if s.image} | {f for s in sections for _, f in s.figures}
    _remove_stale_images(out_dir, images)
    return index


def _remove_stale_images(out_dir, current):
    """Deletes the plot images of an earlier render that this page no longer shows (a section
    that is not in this run), so OUT holds exactly the page and its images."""
    for name in os.listdir(out_dir):
        ours = name.startswith(plot_common.IMAGE_PREFIX) and name.endswith(".png")
        if ours and name not in current:
            os.unlink(os.path.join(out_dir, name))


def main(argv):
    parser = argparse.ArgumentParser(
        prog="render_report", description="Render OUT/index.html from OUT/results.json."
    )
    parser.add_argument("out", metavar="OUT", help="the output directory of `locoid suite -o OUT`")
    parser.add_argument("--results", help="results.json to render (default OUT/results.json)")
    parser.add_argument("--bench", help="a locoid_benchmarks JSON file with the N sweep "
                        "(BM_identify_scaling) for the benchmark section")
    args = parser.parse_args(argv)
    if not os.path.isdir(args.out):
        print(f"render_report: error: {args.out}: expected a directory (the suite's OUT), found "
              f"{'a file' if os.path.exists(args.out) else 'nothing'} "
              "(hint: run `locoid suite -o OUT` first, then render OUT)", file=sys.stderr)
        return 1
    try:
        render(args.out, args.results or os.path.join(args.out, "results.json"), args.bench)
    except ResultsError as e:
        print(f"render_report: error: {e}", file=sys.stderr)
        return 1
    except OSError as e:
        print(f"render_report: error: {e.filename or args.out}: cannot write the report: "
              f"{e.strerror or e} (hint: OUT must be writable)", file=sys.stderr)
        return 1
    # Silent on success: `locoid suite`, which runs this, prints how to open the page.
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
