"""Checks the report's 3D player (reports/synthesis_player.py) in headless Chromium, WebGL drawn
by SwiftShader (no GPU here).

    /usr/bin/python3 tests/reports/check_page.py PAGE.html --screenshot SHOT.png --player

Passes when the page passes check_page.py (images, no network, no
console error up to load) and, in the same Chromium run,
  1. the player loaded its first walk and drew it, and then MIN_FRAMES more frames on demand,
     its clock advancing by STEP_S per frame (the probe turns the player's animation loop off:
     in headless virtual time it comes rarely and keeps the software renderer busy); Pause
     stops the clock, speed 2 x doubles it, and the menu's second walk (if any) loads and draws;
  2. its canvas is not blank: read back (it is made with preserveDrawingBuffer), at least
     MIN_FIGURE_PIXELS pixels of each figure's colour (orange: the synthesized walk; blue: the
     captured one, when the walk has one) and more than the background;
  3. no script error, unhandled rejection or console.error happened during the whole run;
  4. the screenshot of the page was written; the player's canvas as read back is written
     beside it as SHOT-canvas.png.
Otherwise check() returns one line per problem.
"""

import base64
import os

from . import check_page

MIN_FRAMES = 5  # drawn by the probe, STEP_S of playback apart
STEP_S = 0.1
MIN_FIGURE_PIXELS = 200
# WebGL in software takes ~15 s on an idle 2-core machine (check_page's pages ~10 s); the limit
# allows for one loaded by parallel builds and tests (seen: over 50 s).
CHROMIUM_TIMEOUT_S = 150
MARK = "LOCOID-PLAYER-CHECK"
# WebGL through SwiftShader (Chromium's software renderer): the flags that work on this machine
# (/work/.library/env/machines/cpp.md); --disable-gpu alone also falls back to it today.
WEBGL_FLAGS = ("--use-angle=swiftshader", "--enable-unsafe-swiftshader")

PROBE = """<script>
(function () {
  window.LocoidPlayerManualFrames = true;  // no animation loop: the probe draws the frames
  // check_page's probe, first in <head>, collects the errors; those up to load are in its own
  // verdict, the later ones in this one's.
  var errors = window.LocoidPageCheck.errors, atLoad = 0;
  function pixels(canvas) {
    var copy = document.createElement("canvas");
    copy.width = canvas.width;
    copy.height = canvas.height;
    var context = copy.getContext("2d");
    context.drawImage(canvas, 0, 0);
    var data = context.getImageData(0, 0, copy.width, copy.height).data;
    var counts = {orange: 0, blue: 0, background: 0, other: 0};
    for (var i = 0; i < data.length; i += 4) {
      var r = data[i], g = data[i + 1], b = data[i + 2];
      if (r - b > 60 && r > g) counts.orange++;
      else if (b - r > 40) counts.blue++;
      else if (r > 235 && g > 235 && b > 235) counts.background++;
      else counts.other++;
    }
    return counts;
  }
  function verdict(extra) {
    var player = window.LocoidPlayer || {};
    var canvas = document.getElementById("player-canvas");
    var status = document.getElementById("player-status");
    var result = {errors: errors.slice(atLoad), frames: player.framesDrawn || 0,
                  captured: !!(player.figures && player.figures.length > 1),
                  status: status ? status.textContent : null,
                  pixels: canvas ? pixels(canvas) : null,
                  png: canvas ? canvas.toDataURL("image/png") : null};
    var out = document.createElement("pre");
    out.style.display = "none";
    // The mark in two parts: this script's own text, dumped too, must not hold it.
    out.textContent =
        "%(mark_head)s" + "%(mark_tail)s " + JSON.stringify(Object.assign(result, extra));
    document.body.appendChild(out);
  }
  function waitFor(test, then) {
    var waited = 0;
    (function poll() {
      if (test()) return then(true);
      if ((waited += 100) > 4000) return then(false);
      setTimeout(poll, 100);
    })();
  }
  function advance(player, frames) {
    var before = player.t;
    for (var i = 0; i < frames; i++) player.step(%(step)g);
    return player.t - before;
  }
  function control(id, value) {
    var input = document.getElementById(id);
    if (!input) return errors.push("no control #" + id + " in the page");
    if (value === undefined) return input.click();
    input.value = value;
    input.dispatchEvent(new Event("change"));
  }
  window.addEventListener("load", function () {
    atLoad = errors.length;
    waitFor(function () { return window.LocoidPlayer && LocoidPlayer.ready; }, function (ok) {
      if (!ok) return verdict({timeout: true});
      var player = window.LocoidPlayer, result = {};
      // Frames drawn on demand, STEP_S apart: requestAnimationFrame runs only now and then in
      // headless Chromium's virtual time.
      result.advanced_s = advance(player, %(frames)d);
      control("player-play");
      result.paused_s = advance(player, 1);
      control("player-play");
      control("player-speed", "2");
      result.fast_s = advance(player, 1);
      var choice = document.getElementById("player-walk");
      if (!choice || choice.options.length < 2) return verdict(result);
      var second = choice.options[1].value;
      control("player-walk", second);
      waitFor(function () { return player.shown === second; }, function (shown) {
        advance(player, 1);
        result.second = {shown: shown, captured: player.figures.length > 1,
                         pixels: pixels(document.getElementById("player-canvas"))};
        control("player-walk", choice.options[0].value);  // the first walk for the read-back
        verdict(result);
      });
    });
  });
})();
</script>""" % {"mark_head": MARK[:7], "mark_tail": MARK[7:], "frames": MIN_FRAMES,
                "step": STEP_S}


def control_problems(verdict):
    """Pause stops the clock, speed 2 doubles it, the second walk of the menu loads and draws."""
    problems = []
    for key, expected, what in (("paused_s", 0.0, "paused"), ("fast_s", 2 * STEP_S, "at 2 x")):
        if abs(verdict[key] - expected) > 1e-6:
            problems.append(f"{what}, a frame of {STEP_S} s advanced the clock {verdict[key]} s, "
                            f"expected {expected} s")
    second = verdict.get("second")
    if second is not None and not second["shown"]:
        problems.append("the second walk of the menu was never shown")
    elif second is not None and second["pixels"]["orange"] < MIN_FIGURE_PIXELS:
        problems.append(f"the second walk's canvas shows no synthesized figure: {second['pixels']}")
    return problems


def player_problems(verdict):
    errors = verdict["errors"]
    problems = errors[:3] + ([f"... and {len(errors) - 3} more errors"] if len(errors) > 3 else [])
    if verdict.get("timeout"):
        problems.append(f"the player never drew a walk (status: {verdict['status']!r})")
    if not verdict.get("timeout") and abs(verdict["advanced_s"] - MIN_FRAMES * STEP_S) > 1e-6:
        problems.append(f"the player's clock advanced {verdict['advanced_s']} s over "
                        f"{MIN_FRAMES} frames of {STEP_S} s, expected {MIN_FRAMES * STEP_S} s")
    if not verdict.get("timeout"):
        problems += control_problems(verdict)
    pixels = verdict["pixels"]
    if pixels is None:
        return problems + ["no <canvas id=\"player-canvas\"> in the page"]
    figures = [("orange", "the synthesized figure")]
    if verdict["captured"]:
        figures.append(("blue", "the captured figure"))
    for colour, what in figures:
        if pixels[colour] < MIN_FIGURE_PIXELS:
            problems.append(f"the canvas shows {pixels[colour]} {colour} pixels of {what}, "
                            f"expected at least {MIN_FIGURE_PIXELS}: {pixels}")
    if pixels["background"] == 0 or pixels["other"] == 0:
        problems.append(f"the canvas has no background or no grid: {pixels}")
    return problems


def canvas_png(screenshot):
    """Where the player's canvas, as read back, is written: beside the screenshot."""
    return os.path.splitext(screenshot)[0] + "-canvas.png"


def check(page_path, screenshot):
    """(problems, images seen, the player's verdict or None): check_page's checks and the
    player's, in one Chromium run with both probes."""
    found = {}

    def player_verdict(stdout):
        verdict = check_page.dumped(stdout, MARK)
        if verdict is None:
            return ["the player check never finished (no verdict in the dumped DOM)"]
        png = verdict.pop("png", None)
        if png:
            with open(canvas_png(screenshot), "wb") as f:
                f.write(base64.b64decode(png.split(",", 1)[1]))
        found["verdict"] = verdict
        return player_problems(verdict)

    problems, images = check_page.check(page_path, screenshot, PROBE, WEBGL_FLAGS,
                                        player_verdict, CHROMIUM_TIMEOUT_S)
    return problems, images, found.get("verdict")
