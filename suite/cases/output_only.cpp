// Output-only oscillators (the paper's eq. 20, m = 0): sums of lightly damped and undamped
// sinusoids, identified from their free response. Judged on the eigenvalues (frequencies and
// decays), the observability subspace and the free-response fit from each record's own z0.

#include <cmath>
#include <cstdint>
#include <random>
#include <string>
#include <vector>

#include "suite/cases/builders.hpp"
#include "suite/cases/groups.hpp"
#include "suite/results/score_json.hpp"

namespace locoid::suite {
namespace {

struct Oscillator {
  std::string name;
  std::vector<double> frequencies_rad, decay;
  Eigen::Index p, experiments, samples;
  double snr_db;
  bool quick;
};

SuiteCase oscillator_case(const Oscillator& o, std::uint64_t seed) {
  const bool exact = std::isinf(o.snr_db);
  const Eigen::Index n = 2 * static_cast<Eigen::Index>(o.frequencies_rad.size());
  synthetic::ExperimentSpec spec = experiment_spec(o.experiments, o.samples, o.samples, o.snr_db);
  SuiteCase c;
  c.name = "output-only/" + o.name;
  c.group = "output-only";
  c.description =
      std::string(exact ? "noise-free" : std::to_string(static_cast<int>(o.snr_db)) + " dB") +
      ", m = 0: " + std::to_string(o.frequencies_rad.size()) +
      " sinusoids (radius 0.997 .. 1) in " + std::to_string(o.p) +
      " outputs, K = " + std::to_string(o.experiments) + " records, order " +
      (exact ? "auto" : "given");
  c.quick = o.quick;
  c.parameters = {{"seed", seed},
                  {"frequencies_rad", o.frequencies_rad},
                  {"decay", o.decay},
                  {"n", n},
                  {"m", 0},
                  {"p", o.p},
                  {"experiments", o.experiments},
                  {"samples", o.samples},
                  {"snr_db", number_or_null(o.snr_db)}};
  const Variant variant{.options = exact ? IdentifyOptions{} : with_order(n)};
  c.parameters["variants"]["default"] = options_json(variant.options);
  if (exact)
    // Rounding error only; eigenvalues of a well-separated spectrum move by ~eps cond(V).
    c.thresholds = {at_most("eig_match_error", 1e-8),
                    at_most("max_principal_angle_deg", 1e-5),
                    at_least("fit_percent_min", 99.999),
                    at_most("order_error", 0)};
  else
    // 20 dB on N = 1000: the pole error is ~sigma / (a sqrt(N)) ~ 1e-3; the free-response fit is
    // bounded by the noise (1 - 10^(-20/20) = 90 %).
    c.thresholds = {at_most("eig_match_error", 0.01), at_least("fit_percent_mean", 85)};
  c.reported = {"spectral_radius"};
  c.run = [o, seed, spec, variant](const Implementation& implementation) {
    std::mt19937_64 rng(seed);
    const synthetic::SyntheticData data =
        synthetic::sinusoid_experiments(rng, o.frequencies_rad, o.decay, o.p, spec);
    CaseOutcome outcome;
    outcome.runs.push_back(
        run_variant(implementation, data.truth, data.experiments, variant, outcome.scores));
    outcome.runs.back().snr_db = o.snr_db;
    return outcome;
  };
  return c;
}

}  // namespace

Notes add_output_only_cases(Battery& battery) {
  const std::vector<double> w = {0.15, 0.6, 1.4}, r = {0.999, 1.0, 0.997};
  const Oscillator oscillators[] = {
      {"three-modes-exact", w, r, 2, 2, 1000, kNoNoise, true},
      {"three-modes-snr20", w, r, 3, 3, 1000, 20, false},
      {"zig-zag-snr20", {0.4, 1.2}, {1.0, 0.998}, 2, 4, 600, 20, false}};
  std::uint64_t seed = 81;
  for (const Oscillator& o : oscillators) battery.cases.push_back(oscillator_case(o, seed++));
  return {};
}

}  // namespace locoid::suite
