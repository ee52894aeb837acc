"""The synthesis section of the report: plots.synthesis read into typed records (and its errors),
the filmstrips and gait figures drawn from the analytic walker of synthesis_fixture.py, the 3D
player's files and its notes when libjs-three or a BVH is missing (SynthesisPlots); and the
player in headless Chromium on BVHs made by `locoid synth walk` (SynthesisPage, LOCOID_EXE).

    /usr/bin/python3 -m unittest tests.reports.test_synthesis           # from the repository top
    LOCOID_EXE=build/cli/locoid /usr/bin/python3 -m unittest tests.reports.test_synthesis.SynthesisPage

The page of SynthesisPage stays in report-synthesis/ of the current directory (ctest runs this in
the build tree): index.html, the plots, screenshot.png and screenshot-canvas.png (the player's
canvas as read back).
"""

import copy
import dataclasses
import json
import os
import shutil
import subprocess
import tempfile
import unittest
from unittest import mock

import numpy as np

from reports import plot_common, plot_stick_figure, plot_synthesis, render_report, synthesis_player
from reports.results_loader import ResultsError, load_results, validate
from tests.reports import check_player, synthesis_fixture

HERE = os.path.dirname(os.path.abspath(__file__))
FIXTURE = os.path.join(HERE, "fixtures", "results.json")
# Two joints and an End Site, three frames walking 1 m along -z; the root's OFFSET (0, 0.9, 0)
# is not added to its position channels (locoid's reading).
TINY_BVH = """HIERARCHY
ROOT hips
{
  OFFSET 0 0.9 0
  CHANNELS 6 Xposition Yposition Zposition Zrotation Xrotation Yrotation
  JOINT LeftLeg
  {
    OFFSET 0.1 -0.45 0
    CHANNELS 3 Zrotation Xrotation Yrotation
    End Site
    {
      OFFSET 0 -0.45 0
    }
  }
}
MOTION
Frames: 3
Frame Time: 0.5
2 0.92 3 0 0 0 0 0 0
2 0.92 2.5 0 0 0 0 0 0
2 0.92 2 0 0 0 0 0 0
"""

# TINY_BVH below a root that stays at the origin, as Bandai's joint_Root.
STILL_ROOT_BVH = TINY_BVH.replace("ROOT hips\n{\n  OFFSET 0 0.9 0\n", """ROOT still
{
  OFFSET 0 0 0
  CHANNELS 6 Xposition Yposition Zposition Zrotation Xrotation Yrotation
  JOINT hips
  {
  OFFSET 0 0.9 0
""").replace("}\nMOTION", "}\n}\nMOTION").replace("\n2 0.92", "\n0 0 0 0 0 0 2 0.92")


def synthesis_results(cases):
    with open(FIXTURE, encoding="utf-8") as f:
        return synthesis_fixture.add_cases(json.load(f), cases)


def write_results(directory, results):
    path = os.path.join(directory, "results.json")
    with open(path, "w", encoding="utf-8") as f:
        json.dump(results, f)
    return path


WALKS = [
    {"label": "line 1.6", "speed": 1.6, "seconds": 25.0},
    {"label": "arc 1.0", "speed": 1.0, "kind": "arc", "seconds": 3.0},
]


class SynthesisPlots(unittest.TestCase):
    def setUp(self):
        self.out = tempfile.TemporaryDirectory(prefix="locoid-synthesis-test-")
        self.raw = synthesis_results([synthesis_fixture.synthesis_case("synthesis/walks", WALKS)])

    def tearDown(self):
        self.out.cleanup()

    def load(self, raw=None):
        return load_results(write_results(self.out.name, raw or self.raw))

    def walks(self, results):
        return results.cases[-1].implementations[0].plots.synthesis

    def broken(self, edit):
        raw = copy.deepcopy(self.raw)
        edit(raw["cases"][-1]["implementations"][0]["plots"]["synthesis"][0])
        with self.assertRaises(ResultsError) as caught:
            self.load(raw)
        return str(caught.exception)

    def test_records_are_typed_and_the_input_is_kept(self):
        before = copy.deepcopy(self.raw)
        walks = self.walks(validate(self.raw, os.path.join(self.out.name, "results.json")))
        self.assertEqual(self.raw, before)  # the loader built new records
        walk = walks[1]
        self.assertEqual((walk.case, walk.implementation, walk.label),
                         ("synthesis/walks", "reference", "arc 1.0"))
        self.assertEqual(walk.frames, 91)  # 3 s at 30 fps
        self.assertEqual(walk.filmstrip.shape, (11, len(synthesis_fixture.JOINTS), 3))
        self.assertEqual(walk.feet["right"].stance.dtype, bool)
        self.assertAlmostEqual(walk.times_s[-1], 3.0)
        self.assertEqual(walk.bvh_file, os.path.join(self.out.name, "walk.bvh"))
        self.assertEqual(len(walk.captures), 4)
        self.assertAlmostEqual(walk.gait.speed_m_s, 1.0)
        # Frozen down to the numbers, like the loader's other records.
        self.assertIsInstance(walks, tuple)
        with self.assertRaises(dataclasses.FrozenInstanceError):
            walk.label = "changed"
        with self.assertRaises(ValueError):
            walk.filmstrip[0, 0, 0] = 1.0
        with self.assertRaises(ValueError):
            walk.feet["left"].stance[0] = True

    def test_errors_name_the_field(self):
        field = "cases[4].implementations[0].plots.synthesis[0]"
        message = self.broken(lambda w: w["feet"]["left"]["speed_m_s"].pop())
        self.assertIn(f"{field}.feet.left.speed_m_s: expected 751 values", message)
        message = self.broken(lambda w: w.update(case="synthesis/other"))
        self.assertIn(f'{field}.case: expected "synthesis/walks" (the enclosing case)', message)
        message = self.broken(lambda w: w.update(bvh="/tmp/walk.bvh"))
        self.assertIn(f"{field}.bvh: expected a path relative to the folder of results.json",
                      message)
        message = self.broken(lambda w: w["feet"]["right"]["stance"].__setitem__(3, 1))
        self.assertIn(f"{field}.feet.right.stance[3]: expected true or false, found 1", message)
        message = self.broken(lambda w: w["feet"].pop("right"))
        self.assertIn(f"{field}.feet.right: expected this field", message)
        message = self.broken(lambda w: w["filmstrip"]["frames"][2].pop())
        self.assertIn(f"{field}.filmstrip.frames[2]: expected 18 joint positions", message)

    def test_null_values_are_gaps(self):
        raw = copy.deepcopy(self.raw)
        raw["cases"][-1]["implementations"][0]["plots"]["synthesis"][0]["knee_flexion_deg"][
            "left"][5] = None
        self.assertTrue(np.isnan(self.walks(self.load(raw))[0].knee_flexion_deg["left"][5]))

    def test_one_figure_per_walk_and_the_gait_figure(self):
        results = self.load()
        section = plot_synthesis.render(results, self.out.name,
                                        plot_common.ImplementationColors(results))
        self.assertIsNone(section.image)
        self.assertEqual([name for _, name in section.figures],
                         ["plot-synthesis-00.png", "plot-synthesis-01.png",
                          "plot-synthesis-gait.png"])
        for _, name in section.figures:
            self.assertGreater(os.path.getsize(os.path.join(self.out.name, name)), 5000)

    def test_long_walks_show_their_ends(self):
        line, arc = self.walks(self.load())
        self.assertEqual(plot_synthesis.time_windows(line.times_s[-1]), [(0, 10), (15, 25)])
        self.assertEqual(plot_synthesis.time_windows(arc.times_s[-1]), [(0, 3)])
        # 40 m of walking in rows of 8 m: 5 rows, of which the first and last two are drawn.
        _, _, walked = plot_synthesis.unrolled_side_view(line.filmstrip, line.parents)
        rows, cut = plot_synthesis.strip_rows(walked)
        self.assertTrue(cut)
        self.assertEqual(len(rows), 4)
        self.assertEqual(rows[0][0], 0)
        self.assertEqual(rows[-1][-1], len(walked) - 1)
        # Rows count back from the end: the last is a full row, not a fragment.
        self.assertGreater(walked[rows[-1][-1]] - walked[rows[-1][0]], plot_synthesis.ROW_M - 1)

    def test_side_view_unrolls_an_arc(self):
        arc = self.walks(self.load())[1]
        along, up, walked = plot_synthesis.unrolled_side_view(arc.filmstrip, arc.parents)
        # The pelvis walks 3 m along a circle of 2 m: the chords add up to nearly the arc length.
        self.assertAlmostEqual(walked[-1], 3.0, delta=0.01)
        np.testing.assert_allclose(along[:, 0], walked)
        # Each skeleton seen from its own side: its feet stay within a stride of its pelvis.
        self.assertLess(np.abs(along - along[:, :1]).max(), 0.6)
        np.testing.assert_allclose(up, arc.filmstrip[:, :, 1])

    def test_from_above_the_left_is_up(self):
        line, arc = self.walks(self.load())
        _, sideways, _, _ = plot_stick_figure.strip_coordinates(line.filmstrip, line.parents)
        left, right = line.joint_names.index("left_hip"), line.joint_names.index("right_hip")
        self.assertTrue(np.all(sideways[:, left] > 0.05) and np.all(sideways[:, right] < -0.05))
        # The arc turns right (from +x towards +z), drawn along its chord: from above it starts
        # up the page (to the chord's left) and bulges there, away from its centre on the right.
        _, sideways, _, _ = plot_stick_figure.strip_coordinates(arc.filmstrip, arc.parents)
        self.assertGreater(sideways[1, 0], sideways[0, 0])
        self.assertGreater(sideways[len(sideways) // 2, 0], 0.4)

    def test_sides_from_joint_names(self):
        for name, side in (("left_knee", "left"), ("LeftUpLeg", "left"), ("LThigh", "left"),
                           ("knee_l", "left"), ("r_ankle", "right"), ("RightFoot", "right"),
                           ("Hips", None), ("Spine1", None), ("Neck", None)):
            self.assertEqual(plot_synthesis.side_of(name), side, name)

    def test_sections_say_when_there_is_no_synthesis(self):
        results = load_results(FIXTURE)
        for family in (plot_synthesis, synthesis_player):
            colors = plot_common.ImplementationColors(results)
            section = family.render(results, self.out.name, colors)
            self.assertTrue(section.note.startswith("Not in this run: "), section.note)
            self.assertEqual(section.html, "")

    def test_placement_of_a_bvh(self):
        path = os.path.join(self.out.name, "tiny.bvh")
        with open(path, "w", encoding="utf-8") as f:
            f.write(TINY_BVH)
        text, place, leg, root_height = synthesis_player.read_bvh(path)
        self.assertEqual(text, TINY_BVH)
        self.assertAlmostEqual(leg, 0.9)
        self.assertAlmostEqual(root_height, 0.92)
        # player.js reads the root at its channels (2, 0.92, 3), as locoid does (BVHLoader
        # would add the OFFSET): the shift takes it to (0, 0.92, 0).
        np.testing.assert_allclose(place["shift"], [-2.0, 0.0, -3.0])
        self.assertAlmostEqual(place["heading_rad"], -np.pi / 2)  # along -z
        self.assertEqual(place["left_joints"], ["LeftLeg"])
        self.assertEqual(place["detached"], [])
        self.assertEqual(place["positioned"], ["hips"])
        # Below a root that never moves (Bandai's joint_Root), the figure is placed by the joint
        # that travels, and the bone to it is not drawn.
        with open(path, "w", encoding="utf-8") as f:
            f.write(STILL_ROOT_BVH)
        _, place, _, root_height = synthesis_player.read_bvh(path)
        self.assertEqual(place["detached"], ["hips"])
        self.assertEqual(place["positioned"], ["still", "hips"])
        np.testing.assert_allclose(place["shift"], [-2.0, 0.0, -3.0])
        self.assertAlmostEqual(root_height, 0.92)
        self.assertAlmostEqual(place["heading_rad"], -np.pi / 2)
        with open(path, "w", encoding="utf-8") as f:
            f.write(TINY_BVH.replace("2 0.92 2 0 0 0 0 0 0\n", ""))
        with self.assertRaises(synthesis_player.BvhError) as caught:
            synthesis_player.read_bvh(path)
        self.assertIn("expected 3 frames of 9 values, found 18 values", str(caught.exception))

    def test_player_files_and_a_missing_bvh(self):
        with open(os.path.join(self.out.name, "walk.bvh"), "w", encoding="utf-8") as f:
            f.write(TINY_BVH)
        raw = copy.deepcopy(self.raw)
        raw["cases"][-1]["implementations"][0]["plots"]["synthesis"][1]["bvh"] = "gone.bvh"
        results = self.load(raw)
        section = synthesis_player.render(results, self.out.name, None)
        self.assertIn("synthesis/walks (reference): arc 1.0: ", section.note)
        self.assertIn("gone.bvh: No such file or directory", section.note)
        self.assertIn('data-src="player/walk-00.js"', section.html)
        self.assertNotIn("walk-01.js", section.html)
        self.assertEqual(sorted(os.listdir(os.path.join(self.out.name, "player"))),
                         ["BVHLoader.js", "OrbitControls.js", "player.js", "three.min.js",
                          "walk-00.js"])
        with open(os.path.join(self.out.name, "player", "walk-00.js"), encoding="utf-8") as f:
            script = f.read()
        self.assertTrue(script.startswith('LocoidPlayer.walkLoaded("00", {'), script[:80])
        data = json.loads(script[len('LocoidPlayer.walkLoaded("00", '):-len(");\n")])
        self.assertEqual([figure["text"] for figure in data["figures"]], [TINY_BVH])
        # Rendered again without synthesis, the player's files are gone.
        synthesis_player.render(load_results(FIXTURE), self.out.name, None)
        self.assertFalse(os.path.exists(os.path.join(self.out.name, "player")))

    def test_without_libjs_three_the_section_says_so(self):
        results = self.load()
        with mock.patch.object(synthesis_player, "THREE_DIR", os.path.join(self.out.name, "no")):
            section = synthesis_player.render(results, self.out.name, None)
        self.assertIn("needs three.js from Debian's libjs-three, which is not installed",
                      section.note)
        self.assertEqual(section.html, "")
        self.assertFalse(os.path.exists(os.path.join(self.out.name, "player")))


class PlayerChecker(unittest.TestCase):
    """check_player must fail on a player whose canvas stays blank."""

    @unittest.skipUnless(shutil.which("chromium"), "no chromium")
    def test_catches_a_blank_canvas(self):
        with tempfile.TemporaryDirectory(prefix="locoid-blank-player-") as directory:
            page = os.path.join(directory, "index.html")
            with open(page, "w", encoding="utf-8") as f:
                f.write('<!DOCTYPE html><html><head><meta charset="utf-8"></head><body>'
                        '<canvas id="player-canvas" width="200" height="100"></canvas><script>'
                        'window.LocoidPlayer = {ready: true, t: 0, framesDrawn: 1, figures: [],'
                        ' step: function () {}};</script></body></html>')
            problems, _, _ = check_player.check(page, os.path.join(directory, "shot.png"))
        self.assertTrue(any("clock advanced 0 s" in p for p in problems), problems)
        self.assertTrue(any("0 orange pixels" in p for p in problems), problems)
        self.assertIn("no control #player-play in the page", problems)


@unittest.skipUnless(os.environ.get("LOCOID_EXE"), "LOCOID_EXE (the locoid executable) not set")
class SynthesisPage(unittest.TestCase):
    def synth(self, out_dir, name, *options):
        run = subprocess.run([os.environ["LOCOID_EXE"], "synth", "walk", "--fps", "30",
                              *options, "-o", os.path.join(out_dir, name)],
                             capture_output=True, text=True, timeout=60)
        self.assertEqual(run.returncode, 0, run.stderr)

    def test_player_draws_both_walks(self):
        out_dir = os.path.abspath("report-synthesis")
        shutil.rmtree(out_dir, ignore_errors=True)
        os.makedirs(out_dir)
        self.synth(out_dir, "synthesized.bvh")
        self.synth(out_dir, "captured.bvh", "--speed", "1.0", "--step-length", "0.6")
        walks = [{"label": "5 m line and a 90 deg arc", "speed": 1.3, "seconds": 6.0,
                  "bvh": "synthesized.bvh", "captured_bvh": "captured.bvh"},
                 {"label": "without a capture", "speed": 1.3, "kind": "arc",
                  "bvh": "synthesized.bvh"}]
        write_results(out_dir, synthesis_results(
            [synthesis_fixture.synthesis_case("synthesis/procedural", walks)]))
        index = render_report.render(out_dir, os.path.join(out_dir, "results.json"))
        with open(index, encoding="utf-8") as f:
            text = f.read()
        self.assertNotIn("Not shown", text)
        self.assertIn('<canvas id="player-canvas"', text)
        screenshot = os.path.join(out_dir, "screenshot.png")
        problems, _, verdict = check_player.check(index, screenshot)
        self.assertEqual(problems, [])
        self.assertTrue(verdict["captured"])
        # The menu's second walk has no capture: the synthesized figure alone.
        self.assertEqual(verdict["second"]["shown"], True)
        self.assertFalse(verdict["second"]["captured"])
        self.assertEqual(verdict["paused_s"], 0)
        self.assertAlmostEqual(verdict["fast_s"], 2 * check_player.STEP_S)
        self.assertGreater(os.path.getsize(check_player.canvas_png(screenshot)), 10000)


if __name__ == "__main__":
    unittest.main()
