#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include "metrics/model_scores.hpp"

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
  const Eigen::Index n = model.states(), m = model.inputs(), p = model.outputs();
  if (experiments.empty())
    throw std::invalid_argument(who + ": expected at least one experiment, got none");
  if (x0.size() != experiments.size())
    throw std::invalid_argument(who + ": expected one x0 per experiment (" +
                                std::to_string(experiments.size()) + "), got " +
                                std::to_string(x0.size()) +
                                " (hint: use a zero vector of size n when x0 is unknown)");
  const Eigen::VectorXd& u_mean = operating_point.u_mean;
  const Eigen::VectorXd& y_mean = operating_point.y_mean;
  if (u_mean.size() != 0 && u_mean.size() != m)
    throw std::invalid_argument(who + ": operating_point.u_mean: expected 0 or " +
                                std::to_string(m) + " entries, got " +
                                std::to_string(u_mean.size()));
  if (y_mean.size() != 0 && y_mean.size() != p)
    throw std::invalid_argument(who + ": operating_point.y_mean: expected 0 or " +
                                std::to_string(p) + " entries, got " +
                                std::to_string(y_mean.size()));
  // Pass 1: shapes and the per-channel means over all samples. Pass 2: the sums of squares.
  Eigen::Index total = 0;
  Eigen::VectorXd sum_y = Eigen::VectorXd::Zero(p);
  for (std::size_t j = 0; j < experiments.size(); ++j) {
    const Experiment& e = experiments[j];
    const Eigen::Index N = e.y.cols();
    if (e.y.rows() != p)
      throw std::invalid_argument(who + ": " + index_name(j) + ": y: expected " +
                                  std::to_string(p) + " rows, got " + std::to_string(e.y.rows()) +
                                  " (hint: y is p x N)");
    const bool output_only_u = m == 0 && e.u.size() == 0;  // 0 x N or 0 x 0 both mean "no input"
    if (!output_only_u && (e.u.rows() != m || e.u.cols() != N))
      throw std::invalid_argument(who + ": " + index_name(j) + ": u: expected " +
                                  std::to_string(m) + " x " + std::to_string(N) + ", got " +
                                  std::to_string(e.u.rows()) + " x " + std::to_string(e.u.cols()) +
                                  " (hint: u is m x N, with the same N as y)");
    if (x0[j].size() != n)
      throw std::invalid_argument(who + ": " + index_name(j) + ": x0: expected " +
                                  std::to_string(n) + " entries, got " +
                                  std::to_string(x0[j].size()));
    if (!e.y.allFinite() || !e.u.allFinite() || !x0[j].allFinite())
      throw std::invalid_argument(who + ": " + index_name(j) + " contains NaN or Inf");
    sum_y += e.y.rowwise().sum();
    total += N;
  }
  if (total == 0)
    throw std::invalid_argument(who +
                                ": expected at least one sample, got experiments of length 0");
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
