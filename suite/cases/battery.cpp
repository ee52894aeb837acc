#include "cli/suite_cases.hpp"

#include <cmath>
#include <cstdint>
#include <string>
#include <utility>

#include "cli/suite_case_builders.hpp"
#include "cli/suite_cases_groups.hpp"
#include "cli/suite_cases_locomotion.hpp"

namespace locoid::cli {
namespace {

using synthetic::SystemSpec;

/// Noise-free data: every invariant must be recovered to rounding error.
std::vector<Threshold> exact_thresholds(const std::string& prefix) {
  return {at_most(prefix + "markov_rel_error", 1e-9),
          at_most(prefix + "hinf_rel_error", 1e-8),
          at_most(prefix + "eig_match_error", 1e-6),
          at_most(prefix + "max_principal_angle_deg", 1e-4),
          at_least(prefix + "fit_percent_min", 99.999),
          at_most(prefix + "order_error", 0)};
}

void add_exactness_cases(std::vector<SuiteCase>& cases) {
  struct Shape {
    Eigen::Index n, m, p, samples_min, samples_max;
    bool quick;
  };
  const Shape shapes[] = {{1, 1, 1, 200, 400, true},
                          {4, 2, 3, 300, 600, true},
                          {10, 3, 24, 500, 900, true},
                          {6, 1, 1, 300, 600, false},
                          {3, 4, 1, 300, 600, false},
                          {8, 2, 2, 400, 800, false}};
  std::uint64_t seed = 11;
  for (const Shape& s : shapes) {
    const std::string shape =
        "n" + std::to_string(s.n) + "-m" + std::to_string(s.m) + "-p" + std::to_string(s.p);
    cases.push_back(variants_case("exactness/" + shape,
                                  "exactness",
                                  "noise-free, K = 3 experiments of unequal length, order given",
                                  s.quick,
                                  seed++,
                                  system_spec(s.n, s.m, s.p),
                                  experiment_spec(3, s.samples_min, s.samples_max),
                                  {{"", with_order(s.n), false}},
                                  exact_thresholds("")));
  }
  cases.push_back(variants_case("exactness/auto-order-n6-m2-p3",
                                "exactness",
                                "noise-free, order chosen by the default rule: must be n exactly",
                                true,
                                seed++,
                                system_spec(6, 2, 3),
                                experiment_spec(3, 300, 600),
                                {{"", IdentifyOptions{}, false}},
                                exact_thresholds("")));
}

/// Markov error against N at a fixed SNR; the log-log slope of a consistent method is -1/2.
SuiteCase consistency_case() {
  const std::uint64_t seed = 31;
  const SystemSpec system = system_spec(4, 2, 3);
  const std::vector<Eigen::Index> lengths = {500, 2000, 8000};
  const int repetitions = 4;
  const double snr_db = 20;
  SuiteCase c;
  c.name = "consistency/snr20-n4-m2-p3";
  c.group = "consistency";
  c.description =
      "20 dB output noise, K = 3 experiments of N = 500, 2000, 8000 samples (4 noise draws each); "
      "geometric-mean Markov error and its log-log slope in N (about -1/2 when consistent)";
  c.quick = true;
  c.parameters =
      system_json(seed, system, experiment_spec(3, lengths.front(), lengths.back(), snr_db));
  c.parameters["samples"] = lengths;
  c.parameters["repetitions"] = repetitions;
  c.parameters["variants"]["default"] = options_json(with_order(system.n));
  c.thresholds = {{"markov_slope", -0.8, -0.3}};
  c.run = [=](const Implementation& implementation) {
    CaseOutcome outcome;
    Eigen::VectorXd log_n(lengths.size()), log_error(lengths.size());
    for (std::size_t i = 0; i < lengths.size(); ++i) {
      const Eigen::Index N = lengths[i];
      double sum_log = 0;
      for (int r = 0; r < repetitions; ++r) {
        const std::uint64_t data_seed = seed * 1000003u + static_cast<std::uint64_t>(N * 16 + r);
        const Problem problem =
            make_problem(seed, data_seed, system, experiment_spec(3, N, N, snr_db));
        std::map<std::string, double> run_scores;
        const Variant v{
            "N=" + std::to_string(N) + " rep=" + std::to_string(r), with_order(system.n), false};
        outcome.runs.push_back(run_variant(implementation, problem, v, snr_db, run_scores));
        sum_log += std::log10(run_scores[v.label + ".markov_rel_error"]);
      }
      log_n(static_cast<Eigen::Index>(i)) = std::log10(static_cast<double>(N));
      log_error(static_cast<Eigen::Index>(i)) = sum_log / repetitions;
      outcome.scores["markov_rel_error_N" + std::to_string(N)] =
          std::pow(10.0, log_error(static_cast<Eigen::Index>(i)));
    }
    outcome.scores["markov_slope"] = fitted_slope(log_n, log_error);
    return outcome;
  };
  return c;
}

void add_order_selection_cases(std::vector<SuiteCase>& cases) {
  SystemSpec system = system_spec(15, 2, 4);
  system.min_pole_radius = 0.5;
  system.max_pole_radius = 0.9;
  IdentifyOptions noise_floor;  // order auto
  noise_floor.order_rule = OrderRule::kNoiseFloor;
  IdentifyOptions largest_gap;
  largest_gap.order_rule = OrderRule::kLargestGap;
  // Not every one of the 15 modes rises above the noise (the weakest decay fast), so the chosen
  // order itself is reported, not judged. Judged: the default rule's model is at least as good
  // as the largest-gap rule's, and its Markov error stays below a bound per noise level.
  struct Level {
    double snr_db, max_markov_rel_error;
  };
  const Level levels[] = {{30, 0.01}, {20, 0.05}, {10, 0.1}};
  const DeriveScores ratio = [](std::map<std::string, double>& scores) {
    scores["markov_ratio_noise_floor_to_largest_gap"] =
        scores["noise-floor.markov_rel_error"] / scores["largest-gap.markov_rel_error"];
  };
  std::uint64_t seed = 41;
  for (const Level& level : levels) {
    const int snr = static_cast<int>(level.snr_db);
    cases.push_back(
        variants_case("order-selection/snr" + std::to_string(snr) + "-n15",
                      "order-selection",
                      "n = 15 at " + std::to_string(snr) +
                          " dB, K = 5 x N = 1000: the default noise-floor rule beside SLICOT's "
                          "largest gap",
                      snr == 20,
                      seed++,
                      system,
                      experiment_spec(5, 1000, 1000, level.snr_db),
                      {{"noise-floor", noise_floor, false}, {"largest-gap", largest_gap, false}},
                      {at_most("noise-floor.markov_rel_error", level.max_markov_rel_error),
                       at_most("markov_ratio_noise_floor_to_largest_gap", 1.0)},
                      {"noise-floor.order", "largest-gap.order", "largest-gap.markov_rel_error"},
                      ratio));
  }
}

void add_method_cases(std::vector<SuiteCase>& cases) {
  // Multi-dataset against concatenation: only the former respects each experiment's own x0.
  cases.push_back(variants_case(
      "multi-dataset/vs-concatenation",
      "multi-dataset",
      "noise-free, K = 5 short experiments: multi-dataset is exact, one concatenated record is not",
      true,
      51,
      system_spec(4, 2, 3),
      experiment_spec(5, 200, 400),
      {{"multi", with_order(4), false}, {"concatenated", with_order(4), true}},
      {at_most("multi.markov_rel_error", 1e-9), at_least("concatenated.markov_rel_error", 1e-6)}));

  SystemSpec no_d = system_spec(4, 2, 3);
  no_d.feedthrough = false;
  IdentifyOptions fixed = with_order(4);
  fixed.feedthrough = false;
  cases.push_back(
      variants_case("feedthrough/off",
                    "feedthrough",
                    "noise-free, true D = 0: D fixed at 0, and D estimated (must be ~0)",
                    true,
                    52,
                    no_d,
                    experiment_spec(3, 300, 600),
                    {{"fixed", fixed, false}, {"estimated", with_order(4), false}},
                    {at_most("fixed.markov_rel_error", 1e-9),
                     at_most("fixed.d_max_abs", 0),
                     at_most("estimated.markov_rel_error", 1e-9),
                     at_most("estimated.d_max_abs", 1e-8)}));

  IdentifyOptions eq11 = with_order(4);
  eq11.bd = BdMethod::kEq11;
  IdentifyOptions eq16 = with_order(4);
  eq16.x0 = X0Method::kEq16;
  const std::vector<Variant> bd_variants = {{"ls", with_order(4), false}, {"eq11", eq11, false}};
  const std::vector<Variant> x0_variants = {{"ls", with_order(4), false}, {"eq16", eq16, false}};
  cases.push_back(variants_case(
      "bd-method/exact",
      "bd-method",
      "noise-free: joint least squares and eq. (11) must both be exact",
      true,
      53,
      system_spec(4, 2, 3),
      experiment_spec(3, 300, 600),
      bd_variants,
      {at_most("ls.markov_rel_error", 1e-9), at_most("eq11.markov_rel_error", 1e-9)}));
  cases.push_back(
      variants_case("bd-method/snr20",
                    "bd-method",
                    "20 dB: joint least squares beside eq. (11)",
                    false,
                    54,
                    system_spec(4, 2, 3),
                    experiment_spec(5, 1000, 1000, 20),
                    bd_variants,
                    {at_most("ls.markov_rel_error", 0.2), at_most("eq11.markov_rel_error", 0.2)}));
  cases.push_back(variants_case(
      "x0-method/exact",
      "x0-method",
      "noise-free: x0 by least squares and by eq. (16) must both fit exactly",
      true,
      55,
      system_spec(4, 2, 3),
      experiment_spec(3, 300, 600),
      x0_variants,
      {at_least("ls.fit_percent_min", 99.999), at_least("eq16.fit_percent_min", 99.999)}));
  // Short records with large initial states, so that x0 matters for the fit.
  synthetic::ExperimentSpec short_records = experiment_spec(5, 150, 150, 20);
  short_records.x0_scale = 10;
  cases.push_back(variants_case(
      "x0-method/snr20",
      "x0-method",
      "20 dB, K = 5 x N = 150, x0 ~ N(0, 100 I): x0 from the whole record beside eq. (16) from "
      "the first s samples",
      false,
      56,
      system_spec(4, 2, 3),
      short_records,
      x0_variants,
      {at_least("ls.fit_percent_mean", 80), at_least("fit_gain_ls_over_eq16", -0.1)},
      {"eq16.fit_percent_mean"},
      [](std::map<std::string, double>& scores) {
        scores["fit_gain_ls_over_eq16"] =
            scores["ls.fit_percent_mean"] - scores["eq16.fit_percent_mean"];
      }));
}

// Issue 4: poles at radius 0.98-0.999, 10-20 dB, one short record, where unconstrained PO-MOESP
// returns unstable models. Each case runs none, lmi, cg and pad on the same data; the enforced
// ones must be stable, and the scores give the loss of fit, the H-infinity error and the time.
void add_stability_cases(std::vector<SuiteCase>& cases) {
  std::vector<Variant> variants;
  for (StabilityMethod method : {StabilityMethod::kNone,
                                 StabilityMethod::kLmi,
                                 StabilityMethod::kConstraintGeneration,
                                 StabilityMethod::kPad}) {
    Variant v;
    v.label = to_string(method);
    v.options = with_order(4);
    v.options.stability = method;
    variants.push_back(v);
  }
  const double snrs[] = {10, 15, 20};
  for (std::uint64_t k = 0; k < 6; ++k) {
    SystemSpec system = system_spec(4, 1, 2);
    system.min_pole_radius = 0.98;
    system.max_pole_radius = 0.999;
    const double snr = snrs[k % 3];
    const Eigen::Index samples = k < 3 ? 100 : 200;
    cases.push_back(
        variants_case("stability/r0.98-0.999-snr" + std::to_string(static_cast<int>(snr)) + "-N" +
                          std::to_string(samples) + "-" + std::to_string(k),
                      "stability",
                      "lightly damped poles, short noisy record: none beside lmi, cg and pad",
                      k == 0,
                      60 + k,
                      system,
                      experiment_spec(1, samples, samples, snr),
                      variants,
                      {at_most("lmi.spectral_radius", 0.999 + 1e-9),
                       at_most("cg.spectral_radius", 0.999 + 1e-9),
                       at_most("pad.spectral_radius", 1 - 1e-12)},
                      {"none.spectral_radius",
                       "none_unstable",
                       "none.hinf_rel_error",
                       "lmi.hinf_rel_error",
                       "cg.hinf_rel_error",
                       "pad.hinf_rel_error",
                       "none.fit_percent_mean",
                       "lmi.fit_percent_mean",
                       "cg.fit_percent_mean",
                       "pad.fit_percent_mean"},
                      [](std::map<std::string, double>& scores) {
                        scores["none_unstable"] = scores["none.spectral_radius"] >= 1 ? 1.0 : 0.0;
                      }));
  }
}

}  // namespace

std::vector<SuiteCase> builtin_cases(const CaseConfig& config) {
  std::vector<SuiteCase> cases;
  add_exactness_cases(cases);
  cases.push_back(consistency_case());
  add_snr_sweep_cases(cases);
  add_method_cases(cases);
  add_order_selection_cases(cases);
  add_stability_cases(cases);
  add_output_only_cases(cases);
  if (config.data_dir) add_daisy_cases(cases, *config.data_dir);
  for (SuiteCase& c : locomotion_cases(config.data_dir)) cases.push_back(std::move(c));
  return cases;
}

}  // namespace locoid::cli
