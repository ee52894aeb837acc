#!/usr/bin/python3
"""Writes the page of `locoid view` (app/view.hpp) from the data the command measured.

    /usr/bin/python3 reports/render_view.py DATA.json -o PAGE.html

DATA.json (docs/view.md, "The page's data") lists the walk and the captures: each file's path,
skeleton, frame time, metres per unit, floor, filmstrip (world positions every 0.3 s) and gait
figures (metrics/gait_metrics.hpp). The page is one self-contained file: the 3D player
(player.js and three.js from Debian's libjs-three, inlined; synthesis_player.py's placement of
each BVH), the filmstrip (plot_synthesis.py's side view, one skeleton every 0.3 s, walk rows
above the capture rows) as an inline PNG, and the gait figures of the walk beside each
capture's. The data the player and the table show is embedded once, as JSON in
<script type="application/json" id="view-data">. Written through a temporary file and a rename
(atomic_file.py). Bad input ends with one line `render_view: error: ...` on stderr and exit 1.
"""

import argparse
import base64
import io
import json
import os
import sys
from html import escape

if __name__ == "__main__" and not __package__:
    # Run as a file (as `locoid view` does): import the modules as the package `reports`
    # (render_report.py does the same).
    sys.path[0] = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
    __package__ = "reports"
    import reports  # noqa: F401  (the package must be imported before its relative imports)

import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

from . import plot_common  # noqa: E402,F401  (the Agg backend and the report's rcParams)
from .atomic_file import atomic_write  # noqa: E402
from .html_page import CSS  # noqa: E402
from .plot_stick_figure import drawn_parents  # noqa: E402
from .plot_synthesis import (ROW_M, SIDES, STRIP_WIDTH_IN, draw_strip_row,  # noqa: E402
                             row_height_in, side_of, side_view_rows)
from .synthesis_player import (PLAYER_SCRIPT, THREE_DIR, THREE_FILES, BvhError,  # noqa: E402
                               markup, read_bvh, three_missing, three_note)

SCHEMA, VERSION = "locoid-view", 1
WALK_NUMBER = "00"  # the player's one walk


class ViewError(Exception):
    pass


def load(path):
    try:
        with open(path, encoding="utf-8") as f:
            data = json.load(f)
    except (OSError, ValueError) as e:
        raise ViewError(f"{path}: expected the view data JSON of locoid view, found {e}") from None
    if not isinstance(data, dict) or data.get("schema") != SCHEMA or data.get("version") != VERSION:
        raise ViewError(f"{path}: expected schema {SCHEMA!r} version {VERSION}, found "
                        f"{data.get('schema') if isinstance(data, dict) else type(data).__name__!r}"
                        " (hint: the file locoid view writes for this script)")
    if not data.get("files"):
        raise ViewError(f"{path}: files: expected the walk and its captures, found none")
    return data


def _player_figure(entry):
    """The player's figure of one file: its BVH text and placement (synthesis_player.read_bvh),
    in metres (the file's own units from locoid), its floor moved to y = 0."""
    try:
        text, placement, _, _ = read_bvh(entry["path"])
    except OSError as e:
        raise ViewError(f"{entry['file']}: {e.strerror}") from None
    except BvhError as e:
        raise ViewError(str(e)) from None
    scale = entry["meters_per_unit"]
    placement["shift"][1] -= entry["floor_m"] / scale
    return dict(placement, scale=scale, text=text, label=_label(entry))


def _label(entry):
    return f"{entry['role']} {os.path.basename(entry['file'])}"


def filmstrip_png(files):
    """PNG bytes: per file its side-view rows (plot_synthesis.side_view_rows), walk first, every
    row to the same scale."""
    rows = []
    for entry in files:
        names, parents = entry["skeleton"]["joint_names"], entry["skeleton"]["parents"]
        strip = np.asarray(entry["filmstrip"]["frames"], dtype=float)
        drawn = drawn_parents(strip, parents)
        colours = [SIDES[side_of(name)] for name in names]
        interval = entry["filmstrip"]["interval_s"]
        file_rows, cut = side_view_rows(strip, drawn)
        for k, (xs, ys, samples) in enumerate(file_rows):
            title = (f"{_label(entry)}, {samples[0] * interval:.1f}-{samples[-1] * interval:.1f}"
                     f" s" + (" (middle rows left out)" if cut and k == len(file_rows) // 2
                              else ""))
            rows.append((xs, ys, drawn, colours, title))
    heights = [row_height_in(ys) for _, ys, *_ in rows]
    left, right, top, bottom, gap = 0.7, 0.2, 0.2, 0.1, 0.55
    width = STRIP_WIDTH_IN + left + right
    height = sum(heights) + gap * len(heights) + top + bottom
    fig = plt.figure(figsize=(width, height))
    grid = fig.add_gridspec(len(rows), 1, height_ratios=heights, hspace=gap / np.mean(heights),
                            left=left / width, right=1 - right / width,
                            bottom=(bottom + gap) / height, top=1 - top / height)
    for i, (xs, ys, drawn, colours, title) in enumerate(rows):
        draw_strip_row(fig.add_subplot(grid[i, 0]), xs, ys, drawn, colours, title, "height (m)",
                       "distance walked (m)")
    buffer = io.BytesIO()
    try:
        fig.savefig(buffer, format="png", dpi=plot_common.DPI)
    finally:
        plt.close(fig)
    return buffer.getvalue()


def _number(value, spec):
    return "n/a" if value is None else format(value, spec)


def _feet(gait, key, spec, factor=1.0):
    return " / ".join(_number(None if gait[f][key] is None else factor * gait[f][key], spec)
                      for f in ("left", "right"))


# The table's rows: (label, how a file's value is shown).
FIGURES = (
    ("frames, frame rate", lambda e: f"{e['frames']} at {1 / e['frame_time_s']:.4g} fps"),
    ("seconds", lambda e: f"{e['duration_s']:.2f}"),
    ("speed (m/s)", lambda e: _number(e["gait"]["speed_m_s"], ".2f")),
    ("cadence (steps/min)", lambda e: _number(e["gait"]["cadence_steps_min"], ".0f")),
    ("step length (m)", lambda e: _number(e["gait"]["step_length_m"], ".2f")),
    ("knee range per stride (deg): median (min-max)", lambda e: _knee(e["gait"])),
    ("swing toe clearance L / R (cm)", lambda e: _feet(e["gait"], "swing_clearance_cm", ".1f")),
    ("stance toe speed L / R (cm/s, median)",
     lambda e: _feet(e["gait"], "stance_speed_median_cm_s", ".1f")),
    ("planted (still) L / R (%)", lambda e: _feet(e["gait"], "still_fraction", ".0f", 100)),
    ("frames with no foot down",
     lambda e: f"{e['gait']['no_support_frames']} "
               f"({_number(100 * e['gait']['no_support_fraction'], '.1f')} %)"),
)


def _knee(gait):
    strides = [v for v in gait["knee_range_per_stride_deg"] if v is not None]
    if not strides:
        return "n/a"
    return f"{_number(gait['knee_range_deg'], '.0f')} ({min(strides):.0f}-{max(strides):.0f})"


def gait_table(files):
    """One row per file (the walk first), one column per figure."""
    head = "".join(f"<th>{escape(label)}</th>" for label, _ in FIGURES)
    body = "".join(f"<tr><th>{escape(_label(e))}</th>"
                   + "".join(f"<td>{escape(show(e))}</td>" for _, show in FIGURES) + "</tr>"
                   for e in files)
    return (f'<div class="wide"><table><thead><tr><th>file</th>{head}</tr></thead>'
            f"<tbody>{body}</tbody></table></div>")


def _inline_script(text, name):
    if "</script" in text.lower():
        raise ViewError(f"{name}: expected a script without '</script', found one (hint: it "
                        "cannot be inlined in the page)")
    return f"<script>{text}</script>"


def _json_in_html(value):
    # "</" escaped as JSON's "<\/", so no file name or BVH text can end the <script> element.
    return json.dumps(value).replace("</", "<\\/")


def player_html(description):
    """The player (synthesis_player.markup, player.js) with its scripts inlined, and the
    script that hands it the walk's figures from the page's data; or a note why it is absent."""
    missing = three_missing()
    if missing:
        return f'<p class="note">{escape(three_note(missing))}</p>'
    scripts = []
    for source, _ in THREE_FILES:
        with open(os.path.join(THREE_DIR, source), encoding="utf-8") as f:
            scripts.append(_inline_script(f.read(), source))
    with open(PLAYER_SCRIPT, encoding="utf-8") as f:
        scripts.append(_inline_script(f.read(), PLAYER_SCRIPT))
    scripts.append(
        "<script>LocoidPlayer.walkLoaded(" + json.dumps(WALK_NUMBER) + ", (function () {"
        'var data = JSON.parse(document.getElementById("view-data").textContent);'
        "return {description: data.description, figures: data.player};})());</script>")
    return markup([(WALK_NUMBER, description, None)], "".join(scripts))


def page(data):
    files = data["files"]
    figures = [_player_figure(entry) for entry in files]
    captures = files[1:]
    description = f"{_label(files[0])} (orange)" + (
        "" if not captures
        else f" beside {_label(captures[0])} (blue)" if len(captures) == 1
        else f" beside {len(captures)} captures (blue, teal, purple in turn, in the table's order)")
    embedded = {"description": description, "files": [
        {key: e[key] for key in ("file", "role", "frames", "frame_time_s", "duration_s",
                                 "meters_per_unit", "unit", "floor_m", "gait")}
        for e in files], "player": figures}
    image = base64.b64encode(filmstrip_png(files)).decode("ascii")
    title = f"locoid view: {os.path.basename(files[0]['file'])}"
    return (
        '<!DOCTYPE html>\n<html lang="en"><head><meta charset="utf-8">'
        f"<title>{escape(title)}</title><style>{CSS}</style></head><body>"
        f"<header><h1>{escape(title)}</h1></header>"
        f"<p>{escape(description)}. Each figure is turned to start walking to the right, its "
        "own skeleton and frame rate, in metres on a ground of 1 m squares, on one clock in "
        "seconds (a shorter file holds its last frame). Drag to orbit, wheel to zoom, "
        "right-drag to pan.</p>"
        '<script type="application/json" id="view-data">' + _json_in_html(embedded) + "</script>"
        f'<section id="player"><h2>3D player</h2>{player_html(description)}</section>'
        '<section id="gait"><h2>Gait figures</h2><p>metrics/gait_metrics.hpp on each file\'s '
        "own floor (docs/locomotion_data.md, \"Gait metrics\"): planted = the toe slower than "
        "10 cm/s; stance = within 5 cm of the floor; a swing = a run of frames that are not "
        "still and lift the toe out of stance, its clearance the toe's highest point.</p>"
        f"{gait_table(files)}</section>"
        '<section id="filmstrip"><h2>Filmstrip</h2><p>One skeleton every '
        f"{files[0]['filmstrip']['interval_s']:g} s, seen from its right at the distance walked "
        f"(a curved path reads like a line), to scale in rows of up to {ROW_M:g} m; left limbs "
        "blue, right red; the walk's rows first, then each capture's.</p>"
        f'<img id="filmstrip-image" src="data:image/png;base64,{image}" alt="filmstrip"></section>'
        "</body></html>\n"
    )


def render(data_path, page_path):
    text = page(load(data_path))
    with atomic_write(page_path) as f:
        f.write(text)


def main(argv):
    parser = argparse.ArgumentParser(prog="render_view", description=__doc__.splitlines()[0])
    parser.add_argument("data", help="the view data JSON written by locoid view")
    parser.add_argument("-o", "--output", required=True, help="the HTML page to write")
    args = parser.parse_args(argv)
    try:
        render(args.data, args.output)
    except ViewError as e:
        print(f"render_view: error: {e}", file=sys.stderr)
        return 1
    except OSError as e:
        print(f"render_view: error: {e.filename}: {e.strerror}", file=sys.stderr)
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
