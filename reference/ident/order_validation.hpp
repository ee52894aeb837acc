/// @file
/// Choosing the model order by simulation fit on held-out data (`--order-rule validation`).
#pragma once

#include <Eigen/Core>
#include <span>

#include "reference/ident/identify.hpp"

namespace locoid {

/// The held-out fit of every candidate order and the order chosen from it.
struct OrderValidation {
  Eigen::Index order = 0;  ///< the smallest n whose fit is within kValidationTolerance of the best
  Eigen::Index block_rows = 0;  ///< the s every candidate was identified with
  /// fit(n - 1): the held-out simulation fit in percent of order n, averaged over the output
  /// channels and the folds (-inf where identification failed or the simulation diverged).
  Eigen::VectorXd fit;
};

/// Fit points within which a smaller order counts as good as the best: differences below one
/// point are within the fold-to-fold spread measured on the DaISy records (docs/identification.md).
inline constexpr double kValidationTolerance = 1.0;

/// Identifies every order n = 1 .. s - 1 on training data and scores it on held-out data:
/// with several experiments each one is held out in turn (leave one out) and the model is
/// identified from the others; with one experiment the model is identified from its first two
/// thirds and scored on the last third. The held-out part's x0 is estimated on it (least squares
/// over the part), so the score measures the dynamics, not a guessed initial state. s is
/// options.block_rows, or the largest s every training split allows. All other options apply to
/// every candidate. Throws std::invalid_argument when the data are too short to split (each
/// training split needs what identify needs; the held-out part needs at least 2 s samples).
OrderValidation validate_orders(std::span<const Experiment> experiments,
                                const IdentifyOptions& options);

}  // namespace locoid
