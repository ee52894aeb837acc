#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include "metrics/model_scores.hpp"
#include "reference/ident/experiment_checks.hpp"

namespace locoid::metrics {
namespace {

std::string index_name(std::size_t j) { return "experiment " + std::to_string(j); }

/// 100 (1 - num / den) with 0 / 0 = 0 (a perfect prediction of a constant) and x / 0 = inf.
double percent(double num, double den) {
  if (den > 0) return 100.0 * (1.0 - num / den);
  return num > 0 ? -std::numeric_limits<double>::infinity() : 100.0;
}

}  // namespace

FitScores simulation_fit(const StateSpaceModel& model,
                         std::span<const Experiment> experiments,
                         std::span<const Eigen::VectorXd> x0,
                         const OperatingPoint& operating_point) {
  const std::string who = "simulation_fit";
  validate_model(model, who + ": model");
  check_experiments(experiments, who, EmptyInputs::kZeroByNOrEmpty);
  const Eigen::Index n = model.states(), m = model.inputs(), p = model.outputs();
  const Eigen::Index data_m = experiments.front().u.rows(), data_p = experiments.front().y.rows();
  if (data_m != m || data_p != p)
    fail_shape(who,
               "experiments",
               "the model's " + std::to_string(m) + " inputs and " + std::to_string(p) + " outputs",
               std::to_string(data_m) + " and " + std::to_string(data_p),
               "score a model against the data it was identified on");
  if (x0.size() != experiments.size())
    fail_shape(who,
               "x0",
               "one per experiment (" + std::to_string(experiments.size()) + ")",
               std::to_string(x0.size()),
               "use a zero vector of size n when x0 is unknown");
  const Eigen::VectorXd& u_mean = operating_point.u_mean;
  const Eigen::VectorXd& y_mean = operating_point.y_mean;
  if (u_mean.size() != 0 && u_mean.size() != m)
    fail_shape(who,
               "operating_point.u_mean",
               "0 or " + std::to_string(m) + " entries",
               std::to_string(u_mean.size()));
  if (y_mean.size() != 0 && y_mean.size() != p)
    fail_shape(who,
               "operating_point.y_mean",
               "0 or " + std::to_string(p) + " entries",
               std::to_string(y_mean.size()));
  // Pass 1: x0 and the per-channel means over all samples. Pass 2: the sums of squares.
  Eigen::Index total = 0;
  Eigen::VectorXd sum_y = Eigen::VectorXd::Zero(p);
  for (std::size_t j = 0; j < experiments.size(); ++j) {
    if (x0[j].size() != n)
      fail_shape(who,
                 index_name(j) + ": x0",
                 std::to_string(n) + " entries",
                 std::to_string(x0[j].size()));
    if (!x0[j].allFinite())
      throw std::invalid_argument(who + ": " + index_name(j) + ": x0 contains NaN or Inf");
    sum_y += experiments[j].y.rowwise().sum();
    total += experiments[j].y.cols();
  }
  if (total == 0) fail_shape(who, "experiments", "at least one sample", "experiments of length 0");
  const Eigen::VectorXd mean_y = sum_y / static_cast<double>(total);
  Eigen::VectorXd err_sq = Eigen::VectorXd::Zero(p), dev_sq = Eigen::VectorXd::Zero(p);
  // The error's mean and sum of squared deviations, merged across experiments (Chan, Golub and
  // LeVeque 1979) rather than mean(e^2) - mean(e)^2, which cancels when the error has a large
  // constant part.
  Eigen::VectorXd err_mean = Eigen::VectorXd::Zero(p), err_m2 = Eigen::VectorXd::Zero(p);
  Eigen::Index merged = 0;
  for (std::size_t j = 0; j < experiments.size(); ++j) {
    const Experiment& e = experiments[j];
    const Eigen::Index N = e.y.cols();
    Eigen::MatrixXd yhat;
    if (m == 0) {
      yhat = simulate_free(model, x0[j], N);
    } else if (u_mean.size() == 0) {
      yhat = simulate(model, e.u, x0[j]);
    } else {
      yhat = simulate(model, e.u.colwise() - u_mean, x0[j]);
    }
    if (y_mean.size() != 0) yhat.colwise() += y_mean;
    const Eigen::MatrixXd err = e.y - yhat;
    err_sq += err.rowwise().squaredNorm();
    if (N > 0) {
      const Eigen::VectorXd mean_j = err.rowwise().mean();
      const Eigen::VectorXd m2_j = (err.colwise() - mean_j).rowwise().squaredNorm();
      const auto a = static_cast<double>(merged), b = static_cast<double>(N);
      const Eigen::VectorXd delta = mean_j - err_mean;
      err_m2 += m2_j + delta.cwiseAbs2() * (a * b / (a + b));
      err_mean += delta * (b / (a + b));
      merged += N;
    }
    dev_sq += (e.y.colwise() - mean_y).rowwise().squaredNorm();
  }
  FitScores scores;
  scores.fit_percent.resize(p);
  scores.vaf_percent.resize(p);
  const auto count = static_cast<double>(total);
  for (Eigen::Index i = 0; i < p; ++i) {
    scores.fit_percent(i) = percent(std::sqrt(err_sq(i)), std::sqrt(dev_sq(i)));
    scores.vaf_percent(i) = percent(err_m2(i) / count, dev_sq(i) / count);
  }
  scores.fit_percent_mean = scores.fit_percent.mean();
  scores.fit_percent_min = scores.fit_percent.minCoeff();
  scores.vaf_percent_mean = scores.vaf_percent.mean();
  return scores;
}

}  // namespace locoid::metrics
