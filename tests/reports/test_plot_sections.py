"""Which data each plot family draws, and when it says "Not in this run" instead."""

import os
import tempfile
import unittest
from dataclasses import replace

import numpy as np

from reports import (
    plot_common,
    plot_consistency,
    plot_footskate,
    plot_scaling,
    plot_singular_values,
    plot_stability,
    plot_stick_figure,
)
from reports.results_loader import ResultsError, load_results

HERE = os.path.dirname(os.path.abspath(__file__))

FIXTURE = os.path.join(HERE, "fixtures", "results.json")


class PlotSections(unittest.TestCase):
    def setUp(self):
        self.results = load_results(FIXTURE)
        self.colors = plot_common.ImplementationColors(self.results)
        self.out = tempfile.TemporaryDirectory(prefix="locoid-plot-test-")

    def tearDown(self):
        self.out.cleanup()

    def render(self, family, results=None):
        section = family.render(results or self.results, self.out.name, self.colors)
        if section.image:
            self.assertTrue(os.path.isfile(os.path.join(self.out.name, section.image)))
        return section

    def case(self, prefix):
        return next(c for c in self.results.cases if c.name.startswith(prefix))

    def with_case(self, new_case):
        """The results with the case of new_case's name replaced (records are immutable)."""
        return replace(self.results, cases=tuple(
            new_case if c.name == new_case.name else c for c in self.results.cases))

    def with_first_implementation(self, prefix, change):
        """The results with change(implementation) as the first implementation of the case."""
        case = self.case(prefix)
        impls = case.implementations
        return self.with_case(replace(case, implementations=(change(impls[0]),) + impls[1:]))

    def with_locomotion(self, prefix, **fields):
        """The results with the first implementation's plots.locomotion fields replaced."""
        return self.with_first_implementation(prefix, lambda impl: replace(
            impl, plots=replace(impl.plots, locomotion=replace(impl.plots.locomotion, **fields))))

    def locomotion(self, prefix):
        return self.case(prefix).implementations[0].plots.locomotion

    def test_short_names_keep_both_ends(self):
        self.assertEqual(plot_common.short_case_name("stability/r0.98-0.999-snr10-N100-0", 30),
                         "stability/r0.9\u202699-snr10-N100-0")
        self.assertEqual(plot_common.short_case_name("exactness/n1", 30), "exactness/n1")

    def test_colors_are_stable_per_implementation(self):
        self.assertEqual(self.colors.names, ["reference", "slicot", "broken"])
        self.assertNotEqual(self.colors("reference"), self.colors("slicot"))

    def test_consistency_needs_two_record_lengths(self):
        self.assertIsNotNone(self.render(plot_consistency).image)
        case = self.case("consistency/")
        one_n = replace(case, implementations=tuple(  # an SNR sweep at one N is not one
            replace(impl, runs=tuple(replace(run, samples=1000) for run in impl.runs))
            for impl in case.implementations))
        section = self.render(plot_consistency, self.with_case(one_n))
        self.assertIsNone(section.image)
        self.assertTrue(section.note.startswith("Not in this run: "), section.note)

    def test_stability_needs_two_methods_in_a_case(self):
        section = self.render(plot_stability)
        self.assertIsNotNone(section.image)
        header, rows = section.table
        by_method = {row[0]: dict(zip(header, row)) for row in rows}
        self.assertEqual(list(by_method), ["none", "lmi", "cg", "pad"])
        # The fixture's lmi run: relative output error 0.212 -> 0.229, rho 1.0043 -> 0.9989.
        self.assertAlmostEqual(by_method["lmi"]["median loss of fit (%)"], 1.7, places=9)
        self.assertEqual(by_method["lmi"]["stable after (rho < 1)"], "1 of 1")
        self.assertEqual(by_method["none"]["stable after (rho < 1)"], "0 of 1")
        only_lmi = self.with_first_implementation(  # as every identify reports
            "stability/", lambda impl: replace(impl, runs=impl.runs[1:2]))
        self.assertIsNone(self.render(plot_stability, only_lmi).image)

    def test_panels_are_bounded(self):
        template = self.case("exactness/")
        many = replace(self.results, cases=tuple(
            replace(template, name=f"exactness/copy-{k}")
            for k in range(plot_common.MAX_PANELS + 6)))
        section = self.render(plot_singular_values, many)
        self.assertEqual(
            section.note,
            f"The first {plot_common.MAX_PANELS} of {plot_common.MAX_PANELS + 6} cases are shown.",
        )

    def test_footskate_with_a_null_value(self):
        record = self.locomotion("locomotion/").footskate
        right_only = {"right": replace(record["right"], model=None)}
        results = self.with_locomotion("locomotion/", footskate=right_only)
        self.assertIsNotNone(self.render(plot_footskate, results).image)

    def test_stick_figure_along_the_direction_of_travel(self):
        sketch = self.locomotion("locomotion/").stick_figure
        along, sideways, up, spaced = plot_stick_figure.strip_coordinates(sketch.frames,
                                                                          sketch.parents)
        self.assertFalse(spaced)
        # The fixture walks along +x at 1.2 m/s: the root moves forward, not sideways.
        self.assertGreater(along[-1, 0] - along[0, 0], 1.5)
        self.assertLess(np.abs(sideways[:, 0]).max(), 1e-9)
        # Rotated 90 degrees (walking along -z) it reads the same.
        turned = replace(sketch, frames=tuple(
            tuple((z, y, -x) for x, y, z in frame) for frame in sketch.frames))
        along_turned, _, up_turned, _ = plot_stick_figure.strip_coordinates(turned.frames,
                                                                            turned.parents)
        np.testing.assert_allclose(along_turned, along, atol=1e-9)
        np.testing.assert_allclose(up_turned, up)

    def test_stick_figure_in_place_is_spaced(self):
        sketch = self.locomotion("locomotion/").stick_figure
        root = sketch.parents.index(-1)
        in_place = replace(sketch, frames=tuple(
            tuple((x - frame[root][0], y, z) for x, y, z in frame) for frame in sketch.frames))
        along, _, _, spaced = plot_stick_figure.strip_coordinates(in_place.frames,
                                                                  in_place.parents)
        self.assertTrue(spaced)
        self.assertTrue(np.all(np.diff(along[:, root]) > 0))
        results = self.with_locomotion("locomotion/", stick_figure=in_place)
        self.assertIsNotNone(self.render(plot_stick_figure, results).image)

    def test_scaling_draws_the_sweep_and_says_when_it_has_none(self):
        bench = os.path.join(HERE, "fixtures", "nsweep.json")
        section = plot_scaling.render(bench, self.out.name)
        self.assertTrue(os.path.isfile(os.path.join(self.out.name, section.image)))
        header, rows = section.table
        self.assertEqual([row[0] for row in rows], [10_000, 100_000, 1_000_000, 10_000_000])
        self.assertIn("Not in this run", plot_scaling.render(None, self.out.name).note)
        other = os.path.join(self.out.name, "other.json")
        with open(other, "w", encoding="utf-8") as f:
            f.write('{"benchmarks": [{"name": "BM_dgemm/n:2000", "real_time": 1}]}')
        self.assertIn("holds no BM_identify_scaling", plot_scaling.render(other, self.out.name).note)
        with open(other, "w", encoding="utf-8") as f:
            f.write('{"benchmarks": [{"name": "BM_identify_scaling/x", "real_time": 1, '
                    '"time_unit": "ms", "samples": 10}]}')
        with self.assertRaisesRegex(ResultsError, "expected the counter 'source_s'"):
            plot_scaling.render(other, self.out.name)


if __name__ == "__main__":
    unittest.main()
