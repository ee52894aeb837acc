#include "reference/ident/order_validation.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

#include "reference/ident/initial_state.hpp"

namespace locoid {
namespace {

struct Fold {
  std::vector<Experiment> train;
  Experiment held_out;
  std::string name;  ///< which split, for messages
};

// Leave one experiment out; a single record is split at two thirds (the last third held out).
std::vector<Fold> make_folds(std::span<const Experiment> experiments) {
  std::vector<Fold> folds;
  if (experiments.size() == 1) {
    const Experiment& e = experiments.front();
    const Eigen::Index train = 2 * e.samples() / 3;
    folds.push_back({{{e.u.leftCols(train), e.y.leftCols(train)}},
                     {e.u.rightCols(e.samples() - train), e.y.rightCols(e.samples() - train)},
                     "the first two thirds of the record"});
    return folds;
  }
  for (std::size_t k = 0; k < experiments.size(); ++k) {
    Fold fold{{}, experiments[k], "all experiments but " + std::to_string(k)};
    for (std::size_t j = 0; j < experiments.size(); ++j)
      if (j != k) fold.train.push_back(experiments[j]);
    folds.push_back(std::move(fold));
  }
  return folds;
}

// 100 (1 - ||y - yhat|| / ||y - mean y||) per output channel, averaged over the channels; a
// constant channel (no deviation to explain) is left out.
double mean_channel_fit(const Eigen::MatrixXd& y, const Eigen::MatrixXd& yhat) {
  double sum = 0;
  int channels = 0;
  for (Eigen::Index i = 0; i < y.rows(); ++i) {
    const double deviation = (y.row(i).array() - y.row(i).mean()).matrix().norm();
    if (!(deviation > 0)) continue;
    sum += 100.0 * (1.0 - (y.row(i) - yhat.row(i)).norm() / deviation);
    ++channels;
  }
  return channels > 0 ? sum / channels : -std::numeric_limits<double>::infinity();
}

// The held-out fit of one model: x0 by least squares on the held-out part (in the model's
// coordinates: the training operating point removed), then simulation.
double held_out_fit(const IdentifyResult& identified, const Experiment& held_out) {
  const OperatingPoint& op = identified.operating_point;
  Experiment centered = held_out;
  if (op.y_mean.size() > 0) {
    centered.u.colwise() -= op.u_mean;
    centered.y.colwise() -= op.y_mean;
  }
  const InitialState x0 = initial_state_least_squares(identified.model, centered);
  Eigen::MatrixXd yhat = simulate(identified.model, centered.u, x0.x0);
  if (op.y_mean.size() > 0) yhat.colwise() += op.y_mean;
  const double fit = yhat.allFinite() ? mean_channel_fit(held_out.y, yhat)
                                      : -std::numeric_limits<double>::infinity();
  return std::isfinite(fit) ? fit : -std::numeric_limits<double>::infinity();
}

// identify on a fold's training part; a data error names the split it happened on.
IdentifyResult identify_fold(const Fold& fold, const IdentifyOptions& options) {
  try {
    return identify(fold.train, options);
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument("order validation, training part of " + fold.name + ": " +
                                e.what());
  }
}

// The largest s all training splits allow, or the one asked for.
Eigen::Index common_block_rows(const std::vector<Fold>& folds, const IdentifyOptions& options) {
  if (options.block_rows > 0) return options.block_rows;
  Eigen::Index s = std::numeric_limits<Eigen::Index>::max();
  for (const Fold& fold : folds) s = std::min(s, block_rows_default(fold.train, 0));
  return s;
}

}  // namespace

OrderValidation validate_orders(std::span<const Experiment> experiments,
                                const IdentifyOptions& options) {
  if (experiments.empty())
    throw std::invalid_argument("order validation: expected at least one experiment, got none");
  const std::vector<Fold> folds = make_folds(experiments);
  OrderValidation out;
  out.block_rows = common_block_rows(folds, options);
  const Eigen::Index s = out.block_rows;
  for (const Fold& fold : folds)
    if (fold.held_out.samples() < 2 * s)
      throw std::invalid_argument(
          "order validation: expected a held-out part of at least 2 s = " + std::to_string(2 * s) +
          " samples, got " + std::to_string(fold.held_out.samples()) +
          " (hint: a longer record, fewer block rows, or --order-rule noise-floor)");
  out.fit = Eigen::VectorXd::Constant(s - 1, -std::numeric_limits<double>::infinity());
  IdentifyOptions candidate = options;
  candidate.block_rows = s;
  for (Eigen::Index n = 1; n < s; ++n) {
    candidate.order = n;
    double sum = 0;
    for (const Fold& fold : folds)
      sum += held_out_fit(identify_fold(fold, candidate), fold.held_out);
    out.fit(n - 1) = sum / static_cast<double>(folds.size());
  }
  const double best = out.fit.maxCoeff();
  if (!std::isfinite(best))
    throw std::invalid_argument(
        "order validation: no order from 1 to " + std::to_string(s - 1) +
        " gave a finite held-out fit (hint: give the order, or check the data for constant "
        "channels)");
  out.order = 1;
  while (out.fit(out.order - 1) < best - kValidationTolerance) ++out.order;
  return out;
}

}  // namespace locoid
