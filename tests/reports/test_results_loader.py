"""The results.json loader's error messages: one line naming the file, the field, what was
expected, what was found, and a hint; and render_report.py's exit code and stderr on bad input."""

import copy
import dataclasses
import glob
import json
import os
import subprocess
import sys
import tempfile
import unittest

import reports
from reports.results_loader import (
    Results,
    ResultsError,
    StabilityRecord,
    load_results,
    validate,
)

HERE = os.path.dirname(os.path.abspath(__file__))
REPORTS = os.path.dirname(os.path.abspath(reports.__file__))

FIXTURE = os.path.join(HERE, "fixtures", "results.json")


def fixture():
    with open(FIXTURE, encoding="utf-8") as f:
        return json.load(f)


class LoaderErrors(unittest.TestCase):
    def setUp(self):
        self.dir = tempfile.TemporaryDirectory(prefix="locoid-loader-test-")
        self.path = os.path.join(self.dir.name, "results.json")

    def tearDown(self):
        self.dir.cleanup()

    def write(self, text):
        with open(self.path, "w", encoding="utf-8") as f:
            f.write(text)

    def error_of(self, results):
        """The message validate() gives for `results`, checked to be one line with a hint."""
        with self.assertRaises(ResultsError) as caught:
            validate(results, "r.json")
        message = str(caught.exception)
        self.assertNotIn("\n", message)
        self.assertTrue(message.startswith("r.json: "), message)
        self.assertIn("(hint: ", message)
        return message

    def test_fixture_is_valid(self):
        results = load_results(FIXTURE)
        self.assertIsInstance(results, Results)
        self.assertEqual(results.schema_version, 2)
        self.assertEqual(len(results.cases), results.summary.cases)
        # Typed all the way down: the fixture's lmi run has its stability step as a record.
        stability = next(run.stability for case in results.cases for impl in case.implementations
                         for run in impl.runs
                         if run.stability is not None and run.stability.method == "lmi")
        self.assertIsInstance(stability, StabilityRecord)
        self.assertGreater(stability.rho_before, 1)

    def test_validate_leaves_its_input_alone(self):
        """The checked copy fills in what is optional; the caller's object keeps its own."""
        results = fixture()
        del results["cases"][0]["reported"]
        del results["cases"][0]["implementations"][0]["runs"]
        before = copy.deepcopy(results)
        checked = validate(results, "r.json")
        self.assertEqual(results, before)
        self.assertEqual(checked.cases[0].reported, ())
        self.assertEqual(checked.cases[0].implementations[0].runs, ())
        with self.assertRaises(dataclasses.FrozenInstanceError):
            checked.cases[0].passed = False

    def test_committed_baselines_are_valid(self):
        """The suite's committed results.json files (reports/baseline/) are what the renderer
        must read: a schema change on one side only fails here."""
        baselines = sorted(glob.glob(os.path.join(REPORTS, "baseline", "*.json")))
        if not baselines:
            self.skipTest("no reports/baseline/*.json in this checkout")
        for path in baselines:
            with self.subTest(baseline=os.path.basename(path)):
                results = load_results(path)
                self.assertEqual(results.summary.cases, len(results.cases))

    def test_missing_file(self):
        with self.assertRaises(ResultsError) as caught:
            load_results(os.path.join(self.dir.name, "absent.json"))
        message = str(caught.exception)
        self.assertIn("absent.json: expected a results.json file, found no such file", message)
        self.assertIn("locoid suite -o OUT", message)

    def test_directory(self):
        with self.assertRaises(ResultsError) as caught:
            load_results(self.dir.name)
        self.assertIn("found a directory", str(caught.exception))

    def test_truncated_json_names_line_and_column(self):
        self.write('{"schema": "locoid-suite-results",\n "cases": [')
        with self.assertRaises(ResultsError) as caught:
            load_results(self.path)
        message = str(caught.exception)
        self.assertIn(f"{self.path}: line 2 column 12: expected JSON, found ", message)
        self.assertIn("truncated", message)

    def test_nan_literal_is_not_json(self):
        self.write('{"schema": NaN}')
        with self.assertRaises(ResultsError) as caught:
            load_results(self.path)
        self.assertIn("expected JSON numbers, found NaN", str(caught.exception))

    def test_not_utf8(self):
        with open(self.path, "wb") as f:
            f.write(b'{"schema": "\xff"}')
        with self.assertRaises(ResultsError) as caught:
            load_results(self.path)
        self.assertIn("expected UTF-8 JSON text, found a byte that is not UTF-8 at offset 12",
                      str(caught.exception))

    def test_not_an_object(self):
        self.assertIn("expected an object, found an array of 0 items", self.error_of([]))

    def test_wrong_schema_name(self):
        results = fixture()
        results["schema"] = "google-benchmark"
        self.assertIn('schema: expected "locoid-suite-results", found "google-benchmark"',
                      self.error_of(results))

    def test_wrong_schema_version(self):
        results = fixture()
        results["schema_version"] = 99
        message = self.error_of(results)
        self.assertIn("schema_version: expected 1 or 2 or 3 or 4, found 99", message)
        self.assertIn("same checkout", message)

    def test_version_as_string(self):
        results = fixture()
        results["schema_version"] = "2"
        self.assertIn('schema_version: expected 1 or 2 or 3 or 4, found "2"', self.error_of(results))

    def test_missing_required_field(self):
        results = fixture()
        del results["summary"]["failed"]
        self.assertIn("summary.failed: expected this field, found nothing", self.error_of(results))

    def test_summary_must_match_the_cases(self):
        results = fixture()
        results["cases"].pop()
        self.assertIn("summary.cases: expected 3 (the length of cases), found 4",
                      self.error_of(results))
        results = fixture()
        results["cases"][0]["passed"] = True
        self.assertIn("summary.passed: expected 4 passed, 0 failed and 0 not run (as the cases "
                      'say), found "3, 1 and 0"', self.error_of(results))

    def test_deep_path_of_a_wrong_number(self):
        results = fixture()
        results["cases"][1]["implementations"][0]["runs"][2]["singular_values"][3] = "big"
        self.assertIn(
            'cases[1].implementations[0].runs[2].singular_values[3]: expected a number or null, '
            'found "big"',
            self.error_of(results),
        )

    def test_run_score_the_page_reads(self):
        results = fixture()
        results["cases"][1]["implementations"][1]["runs"][0]["scores"]["markov_rel_error"] = "0.1"
        self.assertIn('implementations[1].runs[0].scores.markov_rel_error: expected a number or '
                      'null, found "0.1"', self.error_of(results))

    def test_boolean_is_not_an_order(self):
        results = fixture()
        results["cases"][0]["implementations"][0]["runs"][0]["order"] = True
        self.assertIn("runs[0].order: expected an integer, found true", self.error_of(results))

    def test_pole_shape(self):
        results = fixture()
        results["cases"][0]["implementations"][0]["runs"][0]["poles_estimated"][1] = [0.5]
        self.assertIn("poles_estimated[1]: expected [re, im], found an array of 1 items",
                      self.error_of(results))

    def test_stability_record_needs_rho(self):
        results = fixture()
        del results["cases"][2]["implementations"][0]["runs"][1]["stability"]["rho_after"]
        self.assertIn("runs[1].stability.rho_after: expected this field", self.error_of(results))

    def test_joint_curves_of_unequal_length(self):
        results = fixture()
        loco = results["cases"][3]["implementations"][0]["plots"]["locomotion"]
        loco["joint_curves"][2]["model_deg"].pop()
        message = self.error_of(results)
        self.assertIn("plots.locomotion.joint_curves[2].model_deg: expected 60 values", message)
        self.assertIn("same frames", message)

    def test_joint_curve_component(self):
        results = fixture()
        loco = results["cases"][3]["implementations"][0]["plots"]["locomotion"]
        loco["joint_curves"][0]["component"] = "w"
        self.assertIn('component: expected "x", "y", "z" or "angle", found "w"',
                      self.error_of(results))

    def test_stick_figure_frame_with_a_joint_missing(self):
        results = fixture()
        sketch = results["cases"][3]["implementations"][0]["plots"]["locomotion"]["stick_figure"]
        sketch["frames"][4].pop()
        self.assertIn("stick_figure.frames[4]: expected 8 joint positions", self.error_of(results))

    def test_stick_figure_parent_out_of_range(self):
        results = fixture()
        sketch = results["cases"][3]["implementations"][0]["plots"]["locomotion"]["stick_figure"]
        sketch["parents"][3] = 8
        self.assertIn(
            "stick_figure.parents[3]: expected -1 or a joint index in [0, 8) other than 3",
            self.error_of(results),
        )

    def test_footskate_without_feet(self):
        results = fixture()
        results["cases"][3]["implementations"][0]["plots"]["locomotion"]["footskate"] = {}
        self.assertIn('footskate: expected a "left" or "right" foot', self.error_of(results))

    def test_optional_sections_may_be_absent(self):
        results = fixture()
        for case in results["cases"]:
            for impl in case["implementations"]:
                impl.pop("plots", None)
                impl.pop("stderr", None)
                for run in impl["runs"]:
                    for key in ("samples", "snr_db", "poles_true", "poles_estimated", "stability"):
                        run.pop(key, None)
        results["schema_version"] = 1
        validate(results, "r.json")


class Version3Fields(unittest.TestCase):
    """The fields schema 3 added: how a run and an implementation ended, and who was judged."""

    def test_an_error_is_told_from_a_miss_and_a_comparison_is_marked(self):
        from reports import html_tables

        results = fixture()
        results["schema_version"] = 3
        impl = results["cases"][0]["implementations"][0]
        impl.update(passed=False, end="timed_out", judged=False,
                    errors=["run 'default' of x timed out: cmd timed out after 20 s"])
        impl["runs"][0].update(end="timed_out", status="timed_out", status_source="suite",
                               scores=None, seconds=20.5, seconds_source="wall",
                               wall_seconds=20.5, kept_dir="/k", rerun_command="cmd /k/d.h5")
        results["cases"][0]["passed"] = True  # the comparison does not fail the case
        results["summary"]["passed"] = sum(1 for c in results["cases"] if c["passed"])
        results["summary"]["failed"] = len(results["cases"]) - results["summary"]["passed"]
        checked = validate(results, "r.json")
        impl = checked.cases[0].implementations[0]
        self.assertEqual(impl.runs[0].rerun_command, "cmd /k/d.h5")
        self.assertIn("ERROR", html_tables.impl_verdict(impl))
        self.assertIn("timed_out", html_tables.impl_verdict(impl))
        self.assertIn("(comparison)", html_tables.impl_verdict(impl))
        impl = dataclasses.replace(impl, end="completed", judged=True, verdict="missed")
        self.assertIn("FAIL", html_tables.impl_verdict(impl))
        self.assertNotIn("ERROR", html_tables.impl_verdict(impl))
        section = html_tables.case_section(0, checked.cases[0])
        self.assertIn("rerun: cmd /k/d.h5", section)

    def test_an_unknown_end_is_rejected(self):
        results = fixture()
        results["cases"][0]["implementations"][0]["end"] = "exploded"
        with self.assertRaises(ResultsError) as caught:
            validate(results, "r.json")
        self.assertIn("implementations[0].end: expected \"completed\" or", str(caught.exception))


class RenderCommandErrors(unittest.TestCase):
    """render_report.py: one stderr line `render_report: error: ...`, exit code 1, no page."""

    def run_renderer(self, out_dir):
        return subprocess.run(
            [sys.executable, os.path.join(REPORTS, "render_report.py"), out_dir],
            capture_output=True, text=True, timeout=120,
        )

    def assert_one_error_line(self, result, *fragments):
        self.assertEqual(result.returncode, 1, result.stderr)
        self.assertEqual(result.stdout, "")
        lines = result.stderr.splitlines()
        self.assertEqual(len(lines), 1, result.stderr)
        self.assertTrue(lines[0].startswith("render_report: error: "), lines[0])
        for fragment in fragments:
            self.assertIn(fragment, lines[0])

    def test_missing_results(self):
        with tempfile.TemporaryDirectory() as out:
            result = self.run_renderer(out)
            self.assert_one_error_line(result, "results.json: expected a results.json file",
                                       "no such file")
            self.assertFalse(os.path.exists(os.path.join(out, "index.html")))

    def test_missing_directory(self):
        with tempfile.TemporaryDirectory() as parent:
            result = self.run_renderer(os.path.join(parent, "nope"))
            self.assert_one_error_line(result, "nope: expected a directory", "found nothing")

    def test_bad_schema_leaves_an_old_page_untouched(self):
        with tempfile.TemporaryDirectory() as out:
            index = os.path.join(out, "index.html")
            with open(index, "w") as f:
                f.write("previous page")
            results = fixture()
            results["schema"] = "something-else"
            with open(os.path.join(out, "results.json"), "w") as f:
                json.dump(results, f)
            result = self.run_renderer(out)
            self.assert_one_error_line(result, 'schema: expected "locoid-suite-results"')
            with open(index) as f:
                self.assertEqual(f.read(), "previous page")
            self.assertEqual(sorted(os.listdir(out)), ["index.html", "results.json"])



class Version4Fields(unittest.TestCase):
    """The fields schema 4 added: the four verdicts, not-comparable scores, per-implementation
    counts, stage times that may be null, and what the singular values are of."""

    def v4(self):
        results = fixture()
        results["schema_version"] = 4
        case = results["cases"][0]
        impl = case["implementations"][0]
        name = impl["implementation"]
        case["verdict"] = "not_run"
        case["passed"] = False
        case["not_run"] = [{"implementation": "mine", "judged": True,
                            "reason": "reference-only options (the case uses ...)"}]
        case["measures"] = {"x": "what x measures"}
        impl["judged"] = False
        impl["verdict"] = "passed" if impl["passed"] else "missed"
        impl["not_comparable"] = {"sval": "singular values of output-hankel"}
        for run in impl["runs"]:
            run["stage_seconds"] = {"svd": 0.5, "hankel": None}
        impl["runs"][0]["singular_values_of"] = "output-hankel"
        for other in results["cases"][1:]:
            other["verdict"] = "passed" if other["passed"] else "missed"
        passed = sum(1 for c in results["cases"] if c["verdict"] == "passed")
        results["summary"].update(passed=passed, not_run=1,
                                  failed=len(results["cases"]) - passed - 1)
        results["summary"]["implementations"] = [
            {"name": "mine", "judged": True, "passed": 0, "missed": 0, "errored": 0, "not_run": 4},
            {"name": name, "judged": False, "passed": 3, "missed": 1, "errored": 0, "not_run": 0}]
        return results

    def test_not_run_is_shown_with_its_reason_and_never_as_a_pass(self):
        from reports import html_tables

        checked = validate(self.v4(), "r.json")
        case = checked.cases[0]
        self.assertEqual(case.verdict, "not_run")
        self.assertEqual(case.not_run[0].implementation, "mine")
        info = html_tables.run_info(checked)
        self.assertIn("<b>mine</b> (judged): ", info)
        self.assertIn("0 passed, 0 missed, 0 errored</span>, 4 not run", info)
        self.assertIn("ran no case: nothing was judged", info)
        self.assertIn("1 not run", info)
        overview = html_tables.overview(checked, ["mine"])
        self.assertIn("NOT RUN", overview)
        self.assertIn("reference-only options", overview)
        self.assertNotIn("PASS</span></td><td>", overview.split("</tr>")[1])
        section = html_tables.case_section(0, case)
        self.assertIn("not comparable", section)
        self.assertIn("what x measures", section)
        self.assertIn("output-hankel", section)

    def test_a_verdict_that_contradicts_passed_is_rejected(self):
        results = self.v4()
        results["cases"][0]["verdict"] = "passed"
        with self.assertRaises(ResultsError) as caught:
            validate(results, "r.json")
        self.assertIn('cases[0].verdict: expected "passed" exactly when passed is true',
                      str(caught.exception))
        results = self.v4()
        results["cases"][0]["implementations"][0]["verdict"] = "lucky"
        with self.assertRaises(ResultsError) as caught:
            validate(results, "r.json")
        self.assertIn('implementations[0].verdict: expected "passed" or "missed"',
                      str(caught.exception))

    def test_the_stage_plot_draws_every_row_on_a_log_axis(self):
        from reports import plot_stages

        checked = validate(self.v4(), "r.json")
        bars = plot_stages._bars(checked)
        rows = sum(len(c.implementations) for c in checked.cases)
        self.assertEqual(len(bars), rows)
        # The null stage is left out, not drawn as 0.
        first = bars[0][1]
        self.assertIn("svd", first)
        self.assertNotIn("hankel", first)


if __name__ == "__main__":
    unittest.main()
