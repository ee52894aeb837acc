"""The rendered report in headless Chromium: it loads with every image and no console error, and
a screenshot is written; the checker itself fails on a page with a broken image or a script error.

Outputs stay in the current directory (ctest runs this in the build tree) for a person to open:
report-fixture/ and report-quick/ (index.html, plots, screenshot.png).

    LOCOID_EXE=build/cli/locoid /usr/bin/python3 -m unittest tests.reports.test_report_page  # from the top
"""

import json
import os
import shutil
import subprocess
import tempfile
import unittest

from reports import render_report
from tests.reports import check_page, synthesis_fixture

HERE = os.path.dirname(os.path.abspath(__file__))
# An N sweep of benchmarks/scaling_benchmark.cpp (a copy of reports/bench/vm-2026-12-24-nsweep.json).
BENCH_FIXTURE = os.path.join(HERE, "fixtures", "nsweep.json")

# Every plot section of the page: the families of the suite's results and the benchmark section;
# the fixtures fill all of them.
PLOT_SECTIONS = len(render_report.PLOT_FAMILIES) + 1
# The quick suite lasts ~10 s on an idle 2-core machine; the limit allows for a loaded one.
SUITE_TIMEOUT_S = 240


def fresh_directory(name):
    path = os.path.abspath(name)
    shutil.rmtree(path, ignore_errors=True)
    os.makedirs(path)
    return path


def page_images(index):
    with open(index, encoding="utf-8") as f:
        text = f.read()
    parser = check_page._Resources()
    parser.feed(text)
    return text, parser.images


class Checker(unittest.TestCase):
    """check_page must fail for real on the two kinds of broken page."""

    def check_copy(self, fixture):
        with tempfile.TemporaryDirectory(prefix="locoid-bad-page-") as directory:
            page = os.path.join(directory, fixture)
            shutil.copy(os.path.join(HERE, "fixtures", fixture), page)
            return check_page.check(page, os.path.join(directory, "shot.png"))[0]

    def test_catches_a_broken_image(self):
        problems = self.check_copy("broken_image.html")
        # Both the static check and Chromium itself must see it.
        self.assertIn('<img src="plot-that-was-never-written.png">: no such file beside the page',
                      problems)
        self.assertIn("image did not load: img plot-that-was-never-written.png", problems)

    def test_catches_a_script_error(self):
        problems = self.check_copy("script_error.html")
        self.assertTrue(
            any(p.startswith("script error: Uncaught ReferenceError") for p in problems), problems
        )
        self.assertTrue(any(p.startswith("console: ") and "Uncaught" in p for p in problems),
                        problems)

    def test_catches_an_external_resource(self):
        problems = check_page.static_problems(
            "page.html",
            '<link rel="stylesheet" href="https://cdn.example/x.css"><img src="/abs.png">'
        )
        # The CSS link, the absolute image path, and that image file missing.
        self.assertEqual(len(problems), 3, problems)


class RenderedPages(unittest.TestCase):
    def render_and_check(self, out_dir, min_images, bench=None):
        index = render_report.render(out_dir, os.path.join(out_dir, "results.json"), bench)
        return self.check(index, min_images)

    def check(self, index, min_images):
        out_dir = os.path.dirname(index)
        text, images = page_images(index)
        self.assertGreaterEqual(len(images), min_images)
        problems, loaded = check_page.check(index, os.path.join(out_dir, "screenshot.png"))
        self.assertEqual(problems, [])
        self.assertEqual(loaded, len(images))
        self.assertGreater(os.path.getsize(os.path.join(out_dir, "screenshot.png")), 10000)
        return text

    def test_fixture_report(self):
        out_dir = fresh_directory("report-fixture")
        # The fixture with a synthesis case added (its BVH is not there: the player says so).
        with open(os.path.join(HERE, "fixtures", "results.json"), encoding="utf-8") as f:
            results = json.load(f)
        synthesis_fixture.add_cases(results, [synthesis_fixture.synthesis_case(
            "synthesis/line", [{"label": "10 m line at 1.1 m/s", "speed": 1.1}])])
        with open(os.path.join(out_dir, "results.json"), "w", encoding="utf-8") as f:
            json.dump(results, f)
        text = self.render_and_check(out_dir, PLOT_SECTIONS, BENCH_FIXTURE)
        self.assertNotIn("Not in this run", text)
        for name in ("exactness/n4-m2-p3", "broken on purpose", "command exited with status 1"):
            self.assertIn(name, text)

    def test_results_without_optional_sections(self):
        """Schema version 1 without any optional field: every plot section says so, none fails,
        and the images of an earlier render in the same directory are gone."""
        out_dir = fresh_directory("report-minimal")
        shutil.copy(os.path.join(HERE, "fixtures", "results.json"), out_dir)
        render_report.render(out_dir, os.path.join(out_dir, "results.json"))
        with open(os.path.join(out_dir, "results.json"), "w", encoding="utf-8") as f:
            f.write('{"schema": "locoid-suite-results", "schema_version": 1, "summary": '
                    '{"cases": 1, "passed": 0, "failed": 1}, "cases": [{"name": "empty/case", '
                    '"passed": false, "implementations": [{"implementation": "mine", '
                    '"passed": false, "message": "crashed"}]}]}')
        index = render_report.render(out_dir, os.path.join(out_dir, "results.json"))
        text, images = page_images(index)
        self.assertEqual(images, [])
        self.assertEqual(text.count("Not in this run:"), PLOT_SECTIONS)
        self.assertEqual(sorted(os.listdir(out_dir)), ["index.html", "results.json"])

    @unittest.skipUnless(os.environ.get("LOCOID_EXE"), "LOCOID_EXE (the locoid executable) not set")
    def test_quick_suite_report(self):
        out_dir = fresh_directory("report-quick")
        suite = subprocess.run(
            [os.environ["LOCOID_EXE"], "suite", "--quick", "-o", out_dir],
            capture_output=True, text=True, timeout=SUITE_TIMEOUT_S,
            env=dict(os.environ, OPENBLAS_NUM_THREADS="1"),
        )
        # Exit code 1 is a case that missed a threshold: the report must show it, not fail.
        self.assertIn(suite.returncode, (0, 1), suite.stderr)
        self.assertTrue(os.path.isfile(os.path.join(out_dir, "results.json")), suite.stderr)
        # Singular values and stage times are in every suite run. `locoid suite` renders the page
        # itself with this renderer at the end of a run (checked here as it is); a suite that
        # does not leaves it to the test.
        index = os.path.join(out_dir, "index.html")
        if os.path.isfile(index):
            self.check(index, 2)
        else:
            self.render_and_check(out_dir, 2)


if __name__ == "__main__":
    unittest.main()
