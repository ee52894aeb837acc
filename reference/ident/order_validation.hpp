/// @file
/// Choosing the model order by simulation fit on held-out data (`--order-rule validation`).
#pragma once

#include <Eigen/Core>
#include <span>
#include <string>

#include "reference/ident/identify.hpp"

namespace locoid {

/// The held-out fit of every candidate order and the order chosen from it.
struct OrderValidation {
  /// The chosen n; 0: the default rule's (noise-floor) order on all the data, because no order
  /// beat it by more than kValidationTolerance on every fold, or the data are too short to split.
  Eigen::Index order = 0;
  Eigen::Index block_rows = 0;  ///< the s every candidate was identified with (0 on a fallback)
  /// fit(n - 1): the held-out simulation fit in percent of order n, averaged over the output
  /// channels and the folds (-inf where identification failed, the simulation diverged, or the
  /// candidate was rejected because the stability step would have changed it).
  Eigen::VectorXd fit;
  /// Why the data are too short for the rule (the default rule chose instead); empty otherwise.
  std::string fallback;
};

/// Fit points within which two orders count as equally good: differences below one point are
/// within the fold-to-fold spread measured on the DaISy records (docs/identification.md).
inline constexpr double kValidationTolerance = 1.0;

/// Identifies every order n = 1 .. s - 1 on training data and scores it on held-out data: with
/// several experiments each one is held out in turn (leave one out) and the model is identified
/// from the others; one record gives two folds, its last third held out (trained on the first two
/// thirds) and its first third held out (trained on the last two). The held-out part's x0 is
/// estimated on it (least squares over the part), so the score measures the dynamics, not a
/// guessed initial state. s is options.block_rows, or the largest s every training and held-out
/// part allows. Candidates are identified without the stability step; one the step would change
/// (options enforce stability and rho > 1 - margin) is rejected, except the default rule's order,
/// which is scored as identify would return it. The rule (robust: it never trades the default's
/// order for one that is better on average but worse on some fold):
///   an order n replaces the default rule's order n0_k (noise-floor on fold k's training part)
///   only if fit_k(n) > fit_k(n0_k) + kValidationTolerance on every fold k; among such n, the
///   smallest whose mean fit is within kValidationTolerance of the best; none: order 0.
/// Data too short to split (a held-out part below 2 s samples, or a training part below what
/// identify needs at s) give order 0 with `fallback` saying why, never an error. All other options
/// apply to every candidate. Throws std::invalid_argument on bad option values (s = 1, ...).
OrderValidation validate_orders(std::span<const Experiment> experiments,
                                const IdentifyOptions& options);

}  // namespace locoid
