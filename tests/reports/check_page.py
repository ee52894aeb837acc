#!/usr/bin/python3
"""Checks a static HTML page the way a reader's browser would see it, in headless Chromium.

    /usr/bin/python3 tests/reports/check_page.py PAGE.html --screenshot SHOT.png

Passes (exit 0, one line on stdout) when
  1. the page names no external resource (no http:, https:, protocol-relative or absolute-path
     src/href), and every <img src> is a file beside the page;
  2. in Chromium every <img> has loaded (complete, naturalWidth > 0) and no image failed;
  3. no script error was raised and nothing was written with console.error (caught by a probe
     script, and by Chromium's own console log on stderr);
  4. the screenshot was written (a PNG of the window size).
Otherwise exit 1 with one line per problem on stderr.

The probe runs in a copy of the page (.check-PAGE.html, in the same directory so the relative
image paths resolve), inserted first in <head> so it sees every later error; it writes its verdict
into a hidden element that --dump-dom prints once the virtual time budget has let the page load.
Chromium runs with --no-sandbox (the tests run as root), no GPU, and every host name mapped to
nowhere, so the page can reach no network.
"""

import argparse
import html
import json
import os
import re
import shutil
import subprocess
import sys
import tempfile
from html.parser import HTMLParser

if __name__ == "__main__" and not __package__:
    # Run as a file (as above): put the repository top first on the path instead of
    # tests/reports/, so that --player imports check_player as tests.reports.check_player, as
    # the tests (python3 -m unittest tests.reports.X) do.
    sys.path[0] = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
    __package__ = "tests.reports"
    import tests.reports  # noqa: F401  (the package must be imported before its relative imports)

WINDOW = (1280, 1600)
# Chromium needs ~4 s on an idle 2-core machine; the budget covers a loaded one.
CHROMIUM_TIMEOUT_S = 50
VIRTUAL_TIME_BUDGET_MS = 5000
VERDICT_MARK = "LOCOID-PAGE-CHECK"

PROBE = """<script>
(function () {
  var errors = [], broken = [];
  window.addEventListener("error", function (e) {
    if (e.target && e.target !== window && e.target.tagName) {
      broken.push((e.target.tagName + " " + (e.target.getAttribute("src") || "")).toLowerCase());
    } else {
      errors.push("script error: " + e.message);
    }
  }, true);
  window.addEventListener("unhandledrejection", function (e) {
    errors.push("unhandled rejection: " + e.reason);
  });
  var consoleError = console.error;
  console.error = function () {
    errors.push("console.error: " + Array.prototype.join.call(arguments, " "));
    consoleError.apply(console, arguments);
  };
  window.LocoidPageCheck = {errors: errors};  // for a further probe (check_player.py)
  window.addEventListener("load", function () {
    var images = document.images;
    for (var i = 0; i < images.length; i++) {
      if (!(images[i].complete && images[i].naturalWidth > 0)) {
        var src = "img " + images[i].getAttribute("src");
        if (broken.indexOf(src) < 0) broken.push(src);
      }
    }
    var verdict = document.createElement("pre");
    verdict.style.display = "none";
    verdict.textContent =
        "%s " + JSON.stringify({images: images.length, broken: broken, errors: errors});
    document.body.appendChild(verdict);
  });
})();
</script>""" % VERDICT_MARK


class _Resources(HTMLParser):
    """Every URL-valued attribute of the page, and the <img> sources."""

    def __init__(self):
        super().__init__()
        self.urls, self.images = [], []

    def handle_starttag(self, tag, attrs):
        for name, value in attrs:
            if name in ("src", "href", "srcset", "poster", "data") and value is not None:
                self.urls.append((tag, name, value))
                if tag == "img" and name == "src":
                    self.images.append(value)


def static_problems(page_path, text):
    """External resources and image files that are not beside the page."""
    parser = _Resources()
    parser.feed(text)
    problems = []
    for tag, attribute, url in parser.urls:
        if re.match(r"^([a-z][a-z0-9+.-]*:|//|/)", url, re.IGNORECASE):
            if not url.lower().startswith("data:"):
                problems.append(
                    f"<{tag} {attribute}=\"{url}\"> is not a relative file (no network)")
    if "<img" in text.lower() and not parser.images:
        problems.append("an <img> without src")
    directory = os.path.dirname(os.path.abspath(page_path))
    for src in parser.images:
        if not re.match(r"^[a-z][a-z0-9+.-]*:", src, re.IGNORECASE) and not os.path.isfile(
            os.path.join(directory, src)
        ):
            problems.append(f"<img src=\"{src}\">: no such file beside the page")
    return problems


def with_probe(text, probe=PROBE):
    """The page with the probe first in <head> (or first in the document without a <head>)."""
    match = re.search(r"<head[^>]*>", text, re.IGNORECASE)
    at = match.end() if match else 0
    return text[:at] + probe + text[at:]


def run_chromium(chromium, probe_page, screenshot, profile, extra_flags=(),
                 timeout_s=CHROMIUM_TIMEOUT_S):
    command = [
        chromium,
        *extra_flags,
        "--headless",
        "--no-sandbox",  # run as root in the test environment
        "--disable-gpu",
        "--no-first-run",
        "--disable-extensions",
        "--disable-background-networking",
        "--disable-component-update",
        "--host-resolver-rules=MAP * ~NOTFOUND",  # no network even if the page tried
        "--enable-logging=stderr",
        "--v=0",
        f"--user-data-dir={profile}",
        f"--window-size={WINDOW[0]},{WINDOW[1]}",
        f"--virtual-time-budget={VIRTUAL_TIME_BUDGET_MS}",
        f"--screenshot={screenshot}",
        "--dump-dom",
        "file://" + os.path.abspath(probe_page),
    ]
    return subprocess.run(
        command, capture_output=True, text=True, timeout=timeout_s, errors="replace"
    )


def console_errors(stderr):
    """Chromium's log lines of console messages that report an error."""
    return [
        line.strip()
        for line in stderr.splitlines()
        if ":CONSOLE" in line and re.search(r"Uncaught|Error|Failed to load", line)
    ]


def png_size(path):
    with open(path, "rb") as f:
        header = f.read(24)
    if header[:8] != b"\x89PNG\r\n\x1a\n":
        return None
    return int.from_bytes(header[16:20], "big"), int.from_bytes(header[20:24], "big")


def dumped(stdout, mark):
    """The JSON a probe wrote after `mark` into the dumped DOM (the last one), or None."""
    lines = [line for line in stdout.splitlines() if mark + " " in line]
    if not lines:
        return None
    return json.loads(html.unescape(lines[-1].split(mark + " ", 1)[1].split("</pre>", 1)[0]))


def check(page_path, screenshot, extra_probe="", extra_flags=(), extra_verdict=None,
          timeout_s=CHROMIUM_TIMEOUT_S):
    """The list of problems (empty when the page passes) and the number of images seen.

    A caller checking more (check_player.py) adds a probe of its own (inserted after this one,
    whose errors it can read in window.LocoidPageCheck), Chromium flags, and
    extra_verdict(stdout), which returns the problems its probe found, and a longer time limit."""
    with open(page_path, encoding="utf-8") as f:
        text = f.read()
    problems = static_problems(page_path, text)
    chromium = shutil.which("chromium")
    if chromium is None:
        return problems + ["no chromium on PATH (hint: apt-get install chromium)"], 0
    directory = os.path.dirname(os.path.abspath(page_path))
    probe_page = os.path.join(directory, ".check-" + os.path.basename(page_path))
    with open(probe_page, "w", encoding="utf-8") as f:
        f.write(with_probe(text, PROBE + extra_probe))
    if os.path.exists(screenshot):
        os.unlink(screenshot)
    try:
        with tempfile.TemporaryDirectory(prefix="locoid-chromium-") as profile:
            result = run_chromium(chromium, probe_page, screenshot, profile, extra_flags,
                                  timeout_s)
    except subprocess.TimeoutExpired:
        return problems + [f"Chromium did not finish within {timeout_s} s"], 0
    finally:
        os.unlink(probe_page)
    verdict = dumped(result.stdout, VERDICT_MARK)
    images = 0
    if result.returncode != 0:
        problems.append(f"Chromium exited with status {result.returncode}: "
                        + " | ".join(result.stderr.strip().splitlines()[-3:]))
    if verdict is None:
        problems.append("the page never finished loading (no verdict in the dumped DOM)")
    else:
        images = verdict["images"]
        problems += [f"image did not load: {b}" for b in verdict["broken"]]
        problems += verdict["errors"]
    if extra_verdict is not None:
        problems += extra_verdict(result.stdout)
    problems += [f"console: {line}" for line in console_errors(result.stderr)]
    if not os.path.isfile(screenshot):
        problems.append(f"no screenshot was written to {screenshot}")
    elif png_size(screenshot) != WINDOW:
        problems.append(f"{screenshot}: expected a {WINDOW[0]}x{WINDOW[1]} PNG, "
                        f"found {png_size(screenshot)}")
    return problems, images


def main(argv):
    parser = argparse.ArgumentParser(prog="check_page", description=__doc__.splitlines()[0])
    parser.add_argument("page")
    parser.add_argument("--screenshot", required=True)
    parser.add_argument("--min-images", type=int, default=0,
                        help="fail when the page holds fewer <img> elements than this")
    parser.add_argument("--player", action="store_true",
                        help="check the report's 3D player too (check_player.py)")
    args = parser.parse_args(argv)
    drawn = ""
    if args.player:
        from . import check_player  # here: it imports this module

        problems, images, verdict = check_player.check(args.page, args.screenshot)
        if verdict:
            drawn = (f", the player drew {verdict['frames']} frames (its canvas: "
                     f"{check_player.canvas_png(args.screenshot)})")
    else:
        problems, images = check(args.page, args.screenshot)
    if images < args.min_images and not problems:
        problems.append(f"expected at least {args.min_images} images, found {images}")
    for problem in problems:
        print(f"check_page: {args.page}: {problem}", file=sys.stderr)
    if problems:
        return 1
    print(f"check_page: {args.page}: {images} images loaded{drawn}, no console error, "
          f"screenshot {args.screenshot}")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
