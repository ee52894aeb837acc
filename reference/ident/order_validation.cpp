#include "reference/ident/order_validation.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "reference/ident/detail/identify_checks.hpp"
#include "reference/ident/detail/order_candidates.hpp"
#include "reference/ident/initial_state.hpp"
#include "reference/ident/order_selection.hpp"

namespace locoid {
namespace {

struct Fold {
  std::vector<Experiment> train;
  Experiment held_out;
  std::string name;  ///< which split, for messages
};

// Leave one experiment out. A single record gives two folds: the last third held out (trained on
// the first two thirds) and the first third held out (trained on the last two thirds), so that
// an order is judged on two different stretches of the record, not on one split's luck.
std::vector<Fold> make_folds(std::span<const Experiment> experiments) {
  std::vector<Fold> folds;
  if (experiments.size() == 1) {
    const Experiment& e = experiments.front();
    const Eigen::Index N = e.samples(), third = N / 3;
    folds.push_back({{{e.u.leftCols(N - third), e.y.leftCols(N - third)}},
                     {e.u.rightCols(third), e.y.rightCols(third)},
                     "the first two thirds of the record"});
    folds.push_back({{{e.u.rightCols(N - third), e.y.rightCols(N - third)}},
                     {e.u.leftCols(third), e.y.leftCols(third)},
                     "the last two thirds of the record"});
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

// The candidates of a fold's training part; a data error names the split it happened on.
std::unique_ptr<detail::OrderCandidates> fold_candidates(const Fold& fold,
                                                         const IdentifyOptions& options,
                                                         Eigen::Index s) {
  try {
    return std::make_unique<detail::OrderCandidates>(fold.train, options, s);
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument("order validation, training part of " + fold.name + ": " +
                                e.what());
  }
}

// The s every fold can use: the one asked for, else the largest every training part allows
// (block_rows_default) and every held-out part too (2 s samples for its Hankel windows); 0 with
// the reason in `why` when some fold cannot be identified and scored.
Eigen::Index common_block_rows(const std::vector<Fold>& folds,
                               const IdentifyOptions& options,
                               std::string& why) {
  Eigen::Index s = std::numeric_limits<Eigen::Index>::max();
  Eigen::Index shortest = s;
  for (const Fold& fold : folds) {
    shortest = std::min(shortest, fold.held_out.samples());
    if (options.block_rows == 0) s = std::min(s, block_rows_default(fold.train, 0));
  }
  if (options.block_rows > 0) s = options.block_rows;
  if (options.block_rows == 0) s = std::min(s, shortest / 2);
  if (s >= 2 && shortest >= 2 * s) {
    // Each training part must meet identify's own dimension checks at this s.
    for (const Fold& fold : folds) {
      Eigen::Index K = 0;
      bool long_enough = true;
      for (const Experiment& e : fold.train) {
        long_enough = long_enough && e.samples() >= 2 * s;
        K += std::max<Eigen::Index>(e.samples() - 2 * s + 1, 0);
      }
      const Eigen::Index rows = 2 * s * (fold.train.front().u.rows() + fold.train.front().y.rows());
      if (!long_enough || K < rows) {
        why = "the training part of " + fold.name + " is too short for s = " + std::to_string(s) +
              " block rows";
        return 0;
      }
    }
    return s;
  }
  why = "a held-out part of at least 2 s = " + std::to_string(2 * std::max<Eigen::Index>(s, 2)) +
        " samples is needed, the shortest has " + std::to_string(shortest);
  return 0;
}

// Whether the options enforce stability (auto enforces with inputs, not without: identify.hpp).
bool enforcing(const IdentifyOptions& options, Eigen::Index m) {
  return options.stability == StabilityMethod::kAuto ? m > 0
                                                     : options.stability != StabilityMethod::kNone;
}

}  // namespace

OrderValidation validate_orders(std::span<const Experiment> experiments,
                                const IdentifyOptions& options) {
  detail::check_option_values(options);  // s = 1 would leave no candidate order
  if (experiments.empty())
    throw std::invalid_argument("order validation: expected at least one experiment, got none");
  const std::vector<Fold> folds = make_folds(experiments);
  OrderValidation out;
  const Eigen::Index s = common_block_rows(folds, options, out.fallback);
  if (s == 0) return out;  // the default rule decides (order 0)
  out.block_rows = s;
  const Eigen::Index m = experiments.front().u.rows(), p = experiments.front().y.rows();
  const double kRejected = -std::numeric_limits<double>::infinity();
  const auto folds_count = static_cast<Eigen::Index>(folds.size());
  // fits(n - 1, k): order n's held-out fit on fold k; defaults(k): the default rule's order there.
  Eigen::MatrixXd fits = Eigen::MatrixXd::Constant(s - 1, folds_count, kRejected);
  Eigen::VectorXd default_fit(folds_count);
  // Per fold, the R factor and the SVD are computed once for every order (OrderCandidates).
  // A candidate is identified without the stability step, and one the step would change (its
  // least-squares A has rho > 1 - margin and the options enforce stability) is rejected from
  // that A alone, before its B, D and x0 are estimated. The default order is the exception: its
  // fit is what every other order must beat, stabilized if need be.
  const bool stabilizing = enforcing(options, m);
  const double rho_bar = 1 - options.stability_margin;
  for (Eigen::Index k = 0; k < folds_count; ++k) {
    const Fold& fold = folds[static_cast<std::size_t>(k)];
    const std::unique_ptr<detail::OrderCandidates> candidates = fold_candidates(fold, options, s);
    const Eigen::VectorXd& sigma = candidates->singular_values();
    const Eigen::Index n_default =
        sigma.size() > 0 ? choose_order(sigma, s * p, s * (m + p), s - 1, OrderRule::kNoiseFloor)
                         : 0;
    for (Eigen::Index n = 1; n < s; ++n) {
      const bool unstable = stabilizing && candidates->unconstrained_radius(n) > rho_bar;
      if (unstable && n != n_default) continue;  // rejected
      const IdentifyResult r =
          candidates->identify(n, unstable ? options.stability : StabilityMethod::kNone);
      if (r.status == IdentifyStatus::kNumericalFailure) continue;  // no model: rejected
      fits(n - 1, k) = held_out_fit(r, fold.held_out);
    }
    default_fit(k) = n_default > 0 ? fits(n_default - 1, k) : kRejected;
  }
  out.fit = fits.rowwise().mean();
  // An order replaces the default rule's only if it beats it by more than the tolerance on
  // every fold (its gain is larger than the fold-to-fold noise); among those, the smallest within
  // the tolerance of the best mean fit.
  std::vector<Eigen::Index> better;
  for (Eigen::Index n = 1; n < s; ++n)
    if (((fits.row(n - 1).transpose() - default_fit).array() > kValidationTolerance).all())
      better.push_back(n);
  if (better.empty()) return out;  // order 0: the default rule's
  double best = kRejected;
  for (const Eigen::Index n : better) best = std::max(best, out.fit(n - 1));
  for (const Eigen::Index n : better)
    if (out.fit(n - 1) >= best - kValidationTolerance) {
      out.order = n;
      break;
    }
  return out;
}

}  // namespace locoid
