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

/// Per-channel count, mean and sum of squared deviations of the columns added so far, merged block
/// by block (Chan, Golub and LeVeque 1979) rather than as mean(x^2) - mean(x)^2, which cancels when
/// x has a large constant part. One pass, so that the data are read only once.
struct Moments {
  Eigen::Index count = 0;
  Eigen::VectorXd mean, m2;

  explicit Moments(Eigen::Index channels)
      : mean(Eigen::VectorXd::Zero(channels)), m2(Eigen::VectorXd::Zero(channels)) {}

  void add(const Eigen::MatrixXd& block) {
    if (block.cols() == 0) return;
    const Eigen::VectorXd block_mean = block.rowwise().mean();
    const auto a = static_cast<double>(count), b = static_cast<double>(block.cols());
    const Eigen::VectorXd delta = block_mean - mean;
    m2 += (block.colwise() - block_mean).rowwise().squaredNorm() +
          delta.cwiseAbs2() * (a * b / (a + b));
    mean += delta * (b / (a + b));
    count += block.cols();
  }
};

void check_arguments(const std::string& who,
                     const StateSpaceModel& model,
                     const SampleSource& data,
                     std::span<const Eigen::VectorXd> x0,
                     const OperatingPoint& operating_point,
                     Eigen::Index chunk_samples) {
  validate_model(model, who + ": model");
  const Eigen::Index n = model.states(), m = model.inputs(), p = model.outputs();
  if (data.experiments() == 0)
    fail_shape(who, "experiments", "at least one", "none", "score against the data of the model");
  if (data.inputs() != m || data.outputs() != p)
    fail_shape(who,
               "experiments",
               "the model's " + std::to_string(m) + " inputs and " + std::to_string(p) + " outputs",
               std::to_string(data.inputs()) + " and " + std::to_string(data.outputs()),
               "score a model against the data it was identified on");
  if (x0.size() != data.experiments())
    fail_shape(who,
               "x0",
               "one per experiment (" + std::to_string(data.experiments()) + ")",
               std::to_string(x0.size()),
               "use a zero vector of size n when x0 is unknown");
  for (std::size_t j = 0; j < x0.size(); ++j) {
    if (x0[j].size() != n)
      fail_shape(who,
                 index_name(j) + ": x0",
                 std::to_string(n) + " entries",
                 std::to_string(x0[j].size()));
    if (!x0[j].allFinite())
      throw std::invalid_argument(who + ": " + index_name(j) + ": x0 contains NaN or Inf");
  }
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
  if (chunk_samples < 1)
    fail_shape(who, "chunk_samples", "a positive number of samples", std::to_string(chunk_samples));
}

}  // namespace

FitScores simulation_fit(const StateSpaceModel& model,
                         const SampleSource& data,
                         std::span<const Eigen::VectorXd> x0,
                         const OperatingPoint& operating_point,
                         Eigen::Index chunk_samples) {
  const std::string who = "simulation_fit";
  check_arguments(who, model, data, x0, operating_point, chunk_samples);
  const Eigen::Index p = model.outputs();
  const Eigen::VectorXd& u_mean = operating_point.u_mean;
  const Eigen::VectorXd& y_mean = operating_point.y_mean;
  // One pass: the moments of y (its deviation from the mean over all samples) and of the error
  // e = y - yhat, and the error's sum of squares, each chunk simulated from the state the last
  // one left (simulate_continue).
  Moments y_moments(p), err_moments(p);
  Eigen::VectorXd err_sq = Eigen::VectorXd::Zero(p);
  Eigen::MatrixXd yhat, err;
  for (std::size_t j = 0; j < data.experiments(); ++j) {
    Eigen::VectorXd x = x0[j];
    for_each_chunk(data, j, 0, data.samples(j), chunk_samples, [&](const Experiment& e, auto) {
      if (u_mean.size() == 0)
        yhat = simulate_continue(model, e.u, x);
      else
        yhat = simulate_continue(model, e.u.colwise() - u_mean, x);
      if (y_mean.size() != 0) yhat.colwise() += y_mean;
      err = e.y - yhat;
      err_sq += err.rowwise().squaredNorm();
      err_moments.add(err);
      y_moments.add(e.y);
    });
  }
  if (y_moments.count == 0)
    fail_shape(who, "experiments", "at least one sample", "experiments of length 0");
  FitScores scores;
  scores.fit_percent.resize(p);
  scores.vaf_percent.resize(p);
  const auto count = static_cast<double>(y_moments.count);
  for (Eigen::Index i = 0; i < p; ++i) {
    scores.fit_percent(i) = percent(std::sqrt(err_sq(i)), std::sqrt(y_moments.m2(i)));
    scores.vaf_percent(i) = percent(err_moments.m2(i) / count, y_moments.m2(i) / count);
  }
  scores.fit_percent_mean = scores.fit_percent.mean();
  scores.fit_percent_min = scores.fit_percent.minCoeff();
  scores.vaf_percent_mean = scores.vaf_percent.mean();
  return scores;
}

FitScores simulation_fit(const StateSpaceModel& model,
                         std::span<const Experiment> experiments,
                         std::span<const Eigen::VectorXd> x0,
                         const OperatingPoint& operating_point) {
  check_experiments(experiments, "simulation_fit", EmptyInputs::kZeroByNOrEmpty);
  // Whole records in one chunk each: the scores of the in-memory data are not cut in pieces.
  Eigen::Index longest = 1;
  for (const Experiment& e : experiments) longest = std::max(longest, e.samples());
  return simulation_fit(model, MemorySource(experiments), x0, operating_point, longest);
}

}  // namespace locoid::metrics
