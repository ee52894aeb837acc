// Noise sweeps over the SNR at fixed N (the sweep over N is the consistency case in
// consistency.cpp): with white output noise of standard deviation sigma, PO-MOESP's error is
// O(sigma / sqrt(N)), so log10(error) falls by 1/20 per dB of SNR.

#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

#include "metrics/slope.hpp"
#include "suite/cases/builders.hpp"
#include "suite/cases/groups.hpp"

namespace locoid::suite {
namespace {

SuiteCase snr_sweep_case(std::string name,
                         bool quick,
                         std::uint64_t seed,
                         const synthetic::SystemSpec& system,
                         Eigen::Index experiments,
                         Eigen::Index samples) {
  const std::vector<double> snrs = {40, 30, 20, 10};
  const int repetitions = 3;
  SuiteCase c;
  c.name = std::move(name);
  c.group = "noise";
  c.description = "K = " + std::to_string(experiments) + " x N = " + std::to_string(samples) +
                  " at 40, 30, 20, 10 dB (3 noise draws each): geometric-mean Markov error and "
                  "its slope in log10 per dB (about -1/20: error proportional to the noise "
                  "amplitude)";
  c.quick = quick;
  c.parameters = system_json(seed, system, experiment_spec(experiments, samples, samples));
  c.parameters["snr_db"] = snrs;
  c.parameters["repetitions"] = repetitions;
  c.parameters["variants"]["default"] = options_json(with_order(system.n));
  // -1/20 exactly in the small-noise limit; the measured slopes are -0.048 .. -0.052. The band
  // rejects a method whose error saturates (bias: slope near 0) or collapses.
  c.thresholds = {{"markov_slope_per_db", -0.065, -0.035}};
  c.run = [=](const Implementation& implementation) {
    CaseOutcome outcome;
    Eigen::VectorXd snr(static_cast<Eigen::Index>(snrs.size())), log_error(snr.size());
    for (std::size_t i = 0; i < snrs.size(); ++i) {
      double sum_log = 0;
      for (int r = 0; r < repetitions; ++r) {
        const std::uint64_t data_seed =
            seed * 1000003u + static_cast<std::uint64_t>(snrs[i]) * 16u + static_cast<unsigned>(r);
        const Problem problem = make_problem(
            seed, data_seed, system, experiment_spec(experiments, samples, samples, snrs[i]));
        const Variant v{.label = "snr=" + std::to_string(static_cast<int>(snrs[i])) +
                                 " rep=" + std::to_string(r),
                        .options = with_order(system.n)};
        std::map<std::string, double> run_scores;
        outcome.runs.push_back(run_variant(implementation, problem, v, snrs[i], run_scores));
        sum_log += std::log10(run_scores[v.label + ".markov_rel_error"]);
      }
      const Eigen::Index k = static_cast<Eigen::Index>(i);
      snr(k) = snrs[i];
      log_error(k) = sum_log / repetitions;
      outcome.scores["markov_rel_error_snr" + std::to_string(static_cast<int>(snrs[i]))] =
          std::pow(10.0, log_error(k));
    }
    outcome.scores["markov_slope_per_db"] = metrics::least_squares_slope(snr, log_error);
    return outcome;
  };
  c.reported = {"markov_rel_error_snr40", "markov_rel_error_snr10"};
  return c;
}

}  // namespace

Notes add_noise_cases(Battery& battery) {
  battery.cases.push_back(
      snr_sweep_case("noise/snr-sweep-n4-m2-p3", true, 71, system_spec(4, 2, 3), 3, 1000));
  battery.cases.push_back(
      snr_sweep_case("noise/snr-sweep-n8-m2-p6", false, 72, system_spec(8, 2, 6), 5, 2000));
  return {};
}

}  // namespace locoid::suite
