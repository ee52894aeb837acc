#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

#include "synthetic/detail/random.hpp"
#include "synthetic/random_system.hpp"

namespace locoid::synthetic {
namespace {

void check_spec(const char* who, const ExperimentSpec& spec) {
  const std::string w = who;
  if (spec.experiments < 1)
    throw std::invalid_argument(w + ": experiments: expected >= 1, got " +
                                std::to_string(spec.experiments));
  if (spec.samples_min < 1 || spec.samples_min > spec.samples_max)
    throw std::invalid_argument(
        w + ": expected 1 <= samples_min <= samples_max, got samples_min = " +
        std::to_string(spec.samples_min) + ", samples_max = " + std::to_string(spec.samples_max));
  if (std::isnan(spec.snr_db) || spec.snr_db == -std::numeric_limits<double>::infinity())
    throw std::invalid_argument(w + ": snr_db: expected a finite value or +inf (no noise), got " +
                                std::to_string(spec.snr_db));
  if (!(spec.x0_scale >= 0) || !std::isfinite(spec.x0_scale))
    throw std::invalid_argument(w + ": x0_scale: expected a finite value >= 0, got " +
                                std::to_string(spec.x0_scale));
}

/// Noise of power (mean square of the channel) / 10^(snr / 10), per row of y_clean.
Eigen::MatrixXd add_noise(std::mt19937_64& rng, const Eigen::MatrixXd& y_clean, double snr_db) {
  Eigen::MatrixXd y = y_clean;
  if (snr_db == std::numeric_limits<double>::infinity() || y.cols() == 0) return y;
  const double ratio = std::pow(10.0, -snr_db / 10.0);
  for (Eigen::Index i = 0; i < y.rows(); ++i) {
    const double power = y_clean.row(i).squaredNorm() / static_cast<double>(y.cols());
    const double sigma = std::sqrt(power * ratio);
    for (Eigen::Index t = 0; t < y.cols(); ++t) y(i, t) += sigma * detail::gaussian(rng);
  }
  return y;
}

}  // namespace

SyntheticData random_problem(std::uint64_t seed,
                             const SystemSpec& system,
                             const ExperimentSpec& experiments) {
  std::mt19937_64 rng(seed);
  const StateSpaceModel truth = random_system(rng, system);
  return simulate_experiments(truth, rng, experiments);
}

SyntheticData simulate_experiments(const StateSpaceModel& truth,
                                   std::mt19937_64& rng,
                                   const ExperimentSpec& spec) {
  validate_model(truth, "simulate_experiments: truth");
  check_spec("simulate_experiments", spec);
  SyntheticData data;
  data.truth = truth;
  for (Eigen::Index j = 0; j < spec.experiments; ++j) {
    const Eigen::Index N = detail::uniform_index(rng, spec.samples_min, spec.samples_max);
    Eigen::VectorXd x0 = spec.x0_scale * detail::gaussian_matrix(rng, truth.states(), 1);
    Experiment e;
    e.u = make_input(rng, spec.input, truth.inputs(), N, spec.input_options);
    Eigen::MatrixXd y_clean = simulate(truth, e.u, x0);
    e.y = add_noise(rng, y_clean, spec.snr_db);
    data.experiments.push_back(std::move(e));
    data.x0.push_back(std::move(x0));
    data.y_clean.push_back(std::move(y_clean));
  }
  return data;
}

SyntheticData sinusoid_experiments(std::mt19937_64& rng,
                                   const std::vector<double>& frequencies_rad,
                                   const std::vector<double>& decay,
                                   Eigen::Index p,
                                   const ExperimentSpec& spec) {
  const std::string who = "sinusoid_experiments";
  if (frequencies_rad.empty() || frequencies_rad.size() != decay.size())
    throw std::invalid_argument(who +
                                ": expected as many decay factors as frequencies (>= 1), got " +
                                std::to_string(frequencies_rad.size()) + " frequencies and " +
                                std::to_string(decay.size()) + " decay factors");
  if (p < 1) throw std::invalid_argument(who + ": p: expected >= 1, got " + std::to_string(p));
  check_spec(who.c_str(), spec);
  const std::size_t q = frequencies_rad.size();
  for (std::size_t k = 0; k < q; ++k) {
    const double w = frequencies_rad[k], r = decay[k];
    if (!(w >= 0 && w <= std::numbers::pi))
      throw std::invalid_argument(who + ": frequency " + std::to_string(k) +
                                  ": expected a value in [0, pi] rad/sample, got " +
                                  std::to_string(w));
    if (!(r > 0) || !std::isfinite(r))
      throw std::invalid_argument(who + ": decay " + std::to_string(k) +
                                  ": expected a finite value > 0, got " + std::to_string(r) +
                                  " (hint: 1 = constant amplitude)");
    for (std::size_t l = 0; l < k; ++l)
      if (frequencies_rad[l] == w && decay[l] == r)
        throw std::invalid_argument(who + ": components " + std::to_string(l) + " and " +
                                    std::to_string(k) +
                                    " repeat the same (frequency, decay): expected distinct pairs "
                                    "(hint: a repeated pair has no minimal realization)");
  }
  // The minimal realization: one 2 x 2 rotation block per 0 < w < pi, a 1 x 1 block at 0 and pi.
  auto is_real = [](double w) { return w == 0.0 || w == std::numbers::pi; };
  Eigen::Index n = 0;
  for (double w : frequencies_rad) n += is_real(w) ? 1 : 2;
  const Eigen::MatrixXd mixing = detail::gaussian_matrix(rng, p, static_cast<Eigen::Index>(q));
  SyntheticData data;
  StateSpaceModel& truth = data.truth;
  truth.A = Eigen::MatrixXd::Zero(n, n);
  truth.B = Eigen::MatrixXd::Zero(n, 0);
  truth.C = Eigen::MatrixXd::Zero(p, n);
  truth.D = Eigen::MatrixXd::Zero(p, 0);
  for (Eigen::Index k = 0, i = 0; k < static_cast<Eigen::Index>(q); ++k) {
    const double w = frequencies_rad[static_cast<std::size_t>(k)];
    const double r = decay[static_cast<std::size_t>(k)];
    truth.C.col(i) = mixing.col(k);
    if (is_real(w)) {
      truth.A(i, i) = w == 0.0 ? r : -r;
      i += 1;
    } else {
      // clang-format off
      truth.A.block<2, 2>(i, i) << r * std::cos(w), -r * std::sin(w),
                                   r * std::sin(w),  r * std::cos(w);
      // clang-format on
      i += 2;
    }
  }
  for (Eigen::Index j = 0; j < spec.experiments; ++j) {
    const Eigen::Index N = detail::uniform_index(rng, spec.samples_min, spec.samples_max);
    Eigen::VectorXd x0(n);
    for (Eigen::Index k = 0, i = 0; k < static_cast<Eigen::Index>(q); ++k) {
      const double phi = detail::uniform(rng, 0.0, 2.0 * std::numbers::pi);
      x0(i) = spec.x0_scale * std::cos(phi);
      if (is_real(frequencies_rad[static_cast<std::size_t>(k)])) {
        i += 1;
      } else {
        x0(i + 1) = spec.x0_scale * std::sin(phi);
        i += 2;
      }
    }
    Experiment e;
    e.u = Eigen::MatrixXd::Zero(0, N);
    Eigen::MatrixXd y_clean = simulate_free(truth, x0, N);
    e.y = add_noise(rng, y_clean, spec.snr_db);
    data.experiments.push_back(std::move(e));
    data.x0.push_back(std::move(x0));
    data.y_clean.push_back(std::move(y_clean));
  }
  return data;
}

}  // namespace locoid::synthetic
