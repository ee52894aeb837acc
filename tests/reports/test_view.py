"""The page of `locoid view` (reports/render_view.py): its renderer's one-line errors
(RenderViewErrors), and a page made by `locoid view` from walks of `locoid synth walk` at two frame
rates, loaded in headless Chromium with WebGL through SwiftShader (ViewPage: check_player.py's
checks, as the report's player; skipped where chromium or LOCOID_EXE is absent). The page and
its screenshots stay in view-page/ of the build directory to look at.
"""

import json
import os
import shutil
import subprocess
import sys
import tempfile
import unittest

from reports import render_view
from tests.reports import check_player

RENDERER = os.path.join(os.path.dirname(os.path.abspath(render_view.__file__)), "render_view.py")


class RenderViewErrors(unittest.TestCase):
    def run_renderer(self, data):
        with tempfile.TemporaryDirectory(prefix="locoid-view-") as directory:
            path = os.path.join(directory, "data.json")
            with open(path, "w", encoding="utf-8") as f:
                f.write(data)
            page = os.path.join(directory, "page.html")
            run = subprocess.run([sys.executable, RENDERER, path, "-o", page],
                                 capture_output=True, text=True, timeout=60)
            return run, os.path.exists(page), path

    def test_data_of_another_kind_is_one_line_and_no_page(self):
        run, written, path = self.run_renderer(json.dumps({"schema": "locoid-suite-results"}))
        self.assertEqual(run.returncode, 1)
        self.assertEqual(run.stderr,
                         f"render_view: error: {path}: expected schema 'locoid-view' version 1, "
                         "found 'locoid-suite-results' (hint: the file locoid view writes for "
                         "this script)\n")
        self.assertFalse(written)

    def test_a_bvh_gone_since_it_was_measured_is_named(self):
        data = {"schema": "locoid-view", "version": 1, "files": [
            {"file": "gone.bvh", "path": "/nonexistent/gone.bvh", "role": "walk"}]}
        run, written, _ = self.run_renderer(json.dumps(data))
        self.assertEqual(run.returncode, 1)
        self.assertEqual(run.stderr, "render_view: error: gone.bvh: No such file or directory\n")
        self.assertFalse(written)


@unittest.skipUnless(os.environ.get("LOCOID_EXE"), "LOCOID_EXE (the locoid executable) not set")
class ViewPage(unittest.TestCase):
    def locoid(self, *arguments):
        run = subprocess.run([os.environ["LOCOID_EXE"], *arguments], capture_output=True,
                             text=True, timeout=120)
        self.assertEqual(run.returncode, 0, run.stderr)
        return run

    @unittest.skipUnless(shutil.which("chromium"),
                         "no chromium on PATH: the view page is not loaded in a browser here "
                         "(apt-get install chromium)")
    def test_the_player_draws_the_walk_beside_a_capture_of_another_frame_rate(self):
        out_dir = os.path.abspath("view-page")
        shutil.rmtree(out_dir, ignore_errors=True)
        os.makedirs(out_dir)
        walk, capture = os.path.join(out_dir, "walk.bvh"), os.path.join(out_dir, "capture.bvh")
        self.locoid("synth", "walk", "--fps", "30", "-o", walk)
        self.locoid("synth", "walk", "--fps", "60", "--speed", "1.0", "--step-length", "0.6",
                    "-o", capture)
        page = os.path.join(out_dir, "page.html")
        run = self.locoid("view", walk, capture, "-o", page)
        self.assertIn(f"locoid: wrote {page} (", run.stderr)
        screenshot = os.path.join(out_dir, "screenshot.png")
        problems, images, verdict = check_player.check(page, screenshot)
        self.assertEqual(problems, [])
        self.assertEqual(images, 1)  # the filmstrip, inline
        self.assertTrue(verdict["captured"])  # both figures drawn
        self.assertAlmostEqual(verdict["advanced_s"], check_player.MIN_FRAMES * check_player.STEP_S)
        self.assertGreater(os.path.getsize(check_player.canvas_png(screenshot)), 10000)


if __name__ == "__main__":
    unittest.main()
