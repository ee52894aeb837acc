"""The 3D player of the synthesized walks (plots.synthesis): each walk's BVH beside its captured
BVH, played with three.js from Debian's libjs-three on a ground grid, with play/pause, playback
speed, a time slider and orbiting (drag to turn, wheel to zoom, right-drag to pan).

The section writes OUT/player/: three.js, its BVHLoader and OrbitControls copied from
THREE_DIR, player.js (beside this module), and per walk walk-NN.js, a script holding the BVH
texts and where to put each figure, loaded when the walk is chosen (a page opened from file://
may load scripts but not fetch files), so the page needs no network. Without libjs-three, or
without any readable BVH, the section says so in one line and the rest of the report renders.
"""

import json
import math
import os
from html import escape

from .atomic_file import atomic_write
from .plot_common import PlotSection, absent
from .plot_stick_figure import drawn_parents, root_of
from .plot_synthesis import side_of, walks

ANCHOR, TITLE = "player", "3D player of the synthesized walks"
SHOWS = (
    "Per synthesis walk, the synthesized BVH (orange) beside the captured one (blue; left limbs "
    "darker in both), to scale in metres, each turned so that it starts walking to the right, "
    "side by side on a grid of 1 m squares; the camera follows the pair. Drag to orbit, wheel "
    "to zoom, right-drag to pan."
)
THREE_DIR = "/usr/share/javascript/three"
THREE_FILES = (  # (source inside THREE_DIR, name inside OUT/player)
    ("three.min.js", "three.min.js"),
    ("examples/js/loaders/BVHLoader.js", "BVHLoader.js"),
    ("examples/js/controls/OrbitControls.js", "OrbitControls.js"),
)
PLAYER_DIR = "player"
PLAYER_SCRIPT = os.path.join(os.path.dirname(os.path.abspath(__file__)), "player.js")
SAME_UNITS = (0.7, 1.4)  # a captured leg this many times the synthesized one: same units
HEADING_WINDOW_S = 1.0  # the start heading: the root's travel over the first second
SPEEDS = (0.25, 0.5, 1.0, 2.0)


class BvhError(Exception):
    pass


def _hierarchy(tokens, file):
    """Joints (name, parent, offset, channels) and End Sites (parent, offset) in file order, and
    the token index after MOTION."""
    joints, sites, stack, i = [], [], [], 0
    pending = None
    while i < len(tokens):
        token = tokens[i]
        if token in ("ROOT", "JOINT"):
            pending = ("joint", tokens[i + 1])
            i += 2
        elif token == "End":
            pending = ("site", None)
            i += 2
        elif token == "{":
            parent = stack[-1] if stack else -1
            if pending[0] == "joint":
                joints.append({"name": pending[1], "parent": parent, "offset": (0, 0, 0),
                               "channels": []})
                stack.append(len(joints) - 1)
            else:
                sites.append({"parent": parent, "offset": (0, 0, 0)})
                stack.append(None)
            i += 1
        elif token == "}":
            stack.pop()
            i += 1
        elif token == "OFFSET":
            offset = tuple(float(v) for v in tokens[i + 1:i + 4])
            (sites[-1] if stack[-1] is None else joints[stack[-1]])["offset"] = offset
            i += 4
        elif token == "CHANNELS":
            count = int(tokens[i + 1])
            joints[stack[-1]]["channels"] = tokens[i + 2:i + 2 + count]
            i += 2 + count
        elif token == "MOTION":
            return joints, sites, i + 1
        else:
            i += 1
    raise BvhError(f"{file}: expected a MOTION section, found none (hint: a BVH file)")


def _positions(joints, values, channels, frame):
    """Per joint with position channels, its (x, y, z) at `frame` as locoid reads them: the
    channel values are the joint's translation (the OFFSET where an axis has none)."""
    out, at = {}, frame * channels
    for j, joint in enumerate(joints):
        place = list(joint["offset"])
        for k, channel in enumerate(joint["channels"]):
            if channel.endswith("position"):
                place["XYZ".index(channel[0])] = float(values[at + k])
        if any(c.endswith("position") for c in joint["channels"]):
            out[j] = place
        at += len(joint["channels"])
    return out


def read_bvh(path):
    """The BVH at path: (its text, where player.js puts it without its scale, its rest leg length
    and its placed joint's height at the first frame, both in file units).

    The figure is placed by its first joint that travels: the root, or below a root that never
    moves (Bandai's joint_Root stays at the origin while its Hips walk) that joint, the bone to
    it left undrawn ("detached"), as the filmstrips do (plot_stick_figure.drawn_parents)."""
    with open(path, encoding="utf-8", errors="replace") as f:
        text = f.read()
    tokens = text.split()
    try:
        joints, sites, at = _hierarchy(tokens, path)
        frames, frame_time = int(tokens[at + 1]), float(tokens[at + 4])
        channels = sum(len(j["channels"]) for j in joints)
        later = min(frames - 1, round(HEADING_WINDOW_S / frame_time))
        values = tokens[at + 5:]
        if frames < 1 or len(values) < frames * channels:
            raise BvhError(f"{path}: expected {frames} frames of {channels} values, found "
                           f"{len(values)} values (hint: the file is cut short)")
        first, second = (_positions(joints, values, channels, f) for f in (0, later))
    except (IndexError, ValueError, TypeError, ZeroDivisionError) as e:
        raise BvhError(f"{path}: expected a BVH file, found one it cannot read ({e})") from None
    root = root_of([j["parent"] for j in joints])
    placed = next((j for j in first if first[j] != second[j]), root)
    start, then = first.get(placed, list(joints[placed]["offset"])), second.get(placed, [0, 0, 0])
    leg = _rest_drop(joints, sites)
    dx, dz = then[0] - start[0], then[2] - start[2]
    heading = math.atan2(dz, dx) if math.hypot(dx, dz) > 0.05 * leg else 0.0
    # player.js reads position channels as locoid does (the translation itself, not added to the
    # OFFSET as three.js's BVHLoader does), so the start moves to the origin by its own position.
    return text, {
        "heading_rad": heading, "shift": [-start[0], 0.0, -start[2]],
        "left_joints": [j["name"] for j in joints if side_of(j["name"]) == "left"],
        "detached": [joints[placed]["name"]] if placed != root else [],
        "positioned": [joints[j]["name"] for j in first],
    }, leg, start[1]


def _rest_drop(joints, sites):
    """How far the lowest joint or End Site lies below the root in the rest pose (file units)."""
    heights = []
    for joint in joints:
        parent = joint["parent"]
        heights.append(0.0 if parent < 0 else heights[parent] + joint["offset"][1])
    ends = [heights[s["parent"]] + s["offset"][1] for s in sites]
    return max(1e-9, -min(heights + ends))


def _walk_data(walk):
    """The data script's object for one walk; raises BvhError or OSError."""
    text, synthesized, leg, root_height = read_bvh(walk.bvh_file)
    # The filmstrip's height of the placed joint at t = 0 (metres) gives the file's units.
    metres = walk.filmstrip[0, root_of(drawn_parents(walk.filmstrip, walk.parents)), 1]
    synthesized["scale"] = metres / root_height if metres > 0 and root_height > 0 else 1.0
    data = {"description": f"{walk.case} ({walk.implementation}): {walk.label}: synthesized "
                           f"{walk.bvh} (orange)",
            "figures": [dict(synthesized, text=text)]}
    if walk.captured_bvh_file:
        captured_text, captured, captured_leg, _ = read_bvh(walk.captured_bvh_file)
        # The same units when the legs are alike; another skeleton is scaled to the same leg
        # length (as the paper normalizes a captured pelvis to the training's height).
        same = SAME_UNITS[0] <= captured_leg / leg <= SAME_UNITS[1]
        captured["scale"] = synthesized["scale"] * (1.0 if same else leg / captured_leg)
        data["figures"].append(dict(captured, text=captured_text))
        data["description"] += f" beside captured {walk.captured_bvh} (blue)"
    return data


def _write(out_dir, name, text):
    with atomic_write(os.path.join(out_dir, PLAYER_DIR, name)) as f:
        f.write(text)


def _clear(out_dir, keep):
    """Removes the files of an earlier render in OUT/player that this one does not write."""
    directory = os.path.join(out_dir, PLAYER_DIR)
    if not os.path.isdir(directory):
        return
    ours = {name for _, name in THREE_FILES} | {"player.js"}
    for name in os.listdir(directory):
        mine = name in ours or (name.startswith("walk-") and name.endswith(".js"))
        if mine and name not in keep:
            os.unlink(os.path.join(directory, name))
    if not os.listdir(directory):
        os.rmdir(directory)


def markup(options, scripts):
    """The player's controls and canvas: a menu of (value, label, data script or None) walks,
    then `scripts` (the player's script elements; render_view.py inlines them)."""
    choices = "".join(f'<option value="{number}"'
                      + (f' data-src="{escape(src)}"' if src else "") + f">{escape(label)}</option>"
                      for number, label, src in options)
    speeds = "".join(f'<option value="{s:g}"{" selected" if s == 1 else ""}>{s:g} x</option>'
                     for s in SPEEDS)
    return (
        '<div id="player-box"><p>'
        f'walk <select id="player-walk">{choices}</select> '
        '<button id="player-play" type="button">Pause</button> '
        f'speed <select id="player-speed">{speeds}</select> '
        '<input id="player-time" type="range" min="0" max="1" step="0.001" value="0" '
        'style="width: 30em; vertical-align: middle"> <span id="player-clock"></span></p>'
        '<canvas id="player-canvas" width="1000" height="520" '
        'style="width: 1000px; height: 520px; border: 1px solid #ccc"></canvas>'
        '<p class="note" id="player-status"></p></div>' + scripts
    )


def three_missing():
    """The first of libjs-three's files the player needs that is missing here, or None."""
    for source, _ in THREE_FILES:
        if not os.path.isfile(os.path.join(THREE_DIR, source)):
            return os.path.join(THREE_DIR, source)
    return None


def three_note(missing):
    return (f"The 3D player needs three.js from Debian's libjs-three, which is not installed "
            f"here ({missing} is missing): `apt-get install libjs-three` (or "
            "scripts/bootstrap.sh), then render again.")


def render(results, out_dir, colors):
    entries = walks(results)
    if not entries:
        _clear(out_dir, set())
        return absent(ANCHOR, TITLE, SHOWS, "no implementation result has plots.synthesis")
    missing = three_missing()
    if missing:
        _clear(out_dir, set())
        return PlotSection(ANCHOR, TITLE, SHOWS, None, three_note(missing))
    os.makedirs(os.path.join(out_dir, PLAYER_DIR), exist_ok=True)
    options, problems, written = [], [], set()
    for number, walk in enumerate(entries):
        try:
            data = _walk_data(walk)
        except (OSError, BvhError) as e:
            why = str(e) if isinstance(e, BvhError) else f"{e.filename}: {e.strerror}"
            problems.append(f"{walk.case} ({walk.implementation}): {walk.label}: {why}")
            continue
        name = f"walk-{number:02d}.js"
        _write(out_dir, name, f"LocoidPlayer.walkLoaded({json.dumps(f'{number:02d}')}, "
                              f"{json.dumps(data)});\n")
        written.add(name)
        options.append((f"{number:02d}", f"{walk.case} ({walk.implementation}): {walk.label}",
                        f"{PLAYER_DIR}/{name}"))
    note = ("Not shown: " + "; ".join(problems) + ".") if problems else ""
    if not options:
        _clear(out_dir, set())
        return PlotSection(ANCHOR, TITLE, SHOWS, None,
                           "No walk's BVH could be read, so there is nothing to play. " + note)
    for source, name in THREE_FILES:
        with open(os.path.join(THREE_DIR, source), encoding="utf-8") as f:
            _write(out_dir, name, f.read())
    with open(PLAYER_SCRIPT, encoding="utf-8") as f:
        _write(out_dir, "player.js", f.read())
    _clear(out_dir, written | {name for _, name in THREE_FILES} | {"player.js"})
    scripts = "".join(f'<script src="{PLAYER_DIR}/{name}"></script>'
                      for name in [n for _, n in THREE_FILES] + ["player.js"])
    return PlotSection(ANCHOR, TITLE, SHOWS, None, note, html=markup(options, scripts))
