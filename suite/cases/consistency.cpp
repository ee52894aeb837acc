// Consistency: the Markov error against N at a fixed SNR. With white output noise PO-MOESP's
// error is O(1 / sqrt(N)), so the log-log slope of a consistent method is -1/2.

#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

#include "metrics/slope.hpp"
#include "suite/cases/builders.hpp"
#include "suite/cases/groups.hpp"

namespace locoid::suite {

Notes add_consistency_cases(Battery& battery) {
  const std::uint64_t seed = 31;
  const synthetic::SystemSpec system = system_spec(4, 2, 3);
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
        const Variant v{.label = "N=" + std::to_string(N) + " rep=" + std::to_string(r),
                        .options = with_order(system.n)};
        outcome.runs.push_back(run_variant(implementation, problem, v, snr_db, run_scores));
        sum_log += std::log10(run_scores[v.label + ".markov_rel_error"]);
      }
      log_n(static_cast<Eigen::Index>(i)) = std::log10(static_cast<double>(N));
      log_error(static_cast<Eigen::Index>(i)) = sum_log / repetitions;
      outcome.scores["markov_rel_error_N" + std::to_string(N)] =
          std::pow(10.0, log_error(static_cast<Eigen::Index>(i)));
    }
    outcome.scores["markov_slope"] = metrics::least_squares_slope(log_n, log_error);
    return outcome;
  };
  battery.cases.push_back(std::move(c));
  return {};
}

}  // namespace locoid::suite
