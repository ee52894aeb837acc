/// @file
/// The linear regression behind the joint B/D/x0 least squares and the whole-record x0 estimate:
///   y_t = C A^t x0 + sum_{k<t} C A^{t-1-k} B u_k + D u_t         (../shared/DESIGN.md 2.1, 2.2)
/// is linear in (x0, vec B, vec D) once A and C are known. Its rows are folded into a
/// QrAccumulator a chunk of samples at a time, so long records need bounded memory.
#pragma once

#include <Eigen/Core>
#include <cstddef>

#include "reference/ident/detail/least_squares.hpp"
#include "reference/ident/sample_source.hpp"
#include "reference/ident/state_space.hpp"

namespace locoid::detail {

/// Which unknowns the regression has besides x0.
enum class RegressorUnknowns {
  kX0,                ///< B and D known (model.B, model.D): columns [C A^t | y_t - forced_t]
  kX0BD,              ///< columns [C A^t | d/dvecB | d/dvecD | y_t]
  kX0BNoFeedthrough,  ///< D = 0: columns [C A^t | d/dvecB | y_t]
};

/// Columns of the regression for the given unknowns (n + unknowns of B, D + 1 for y).
Eigen::Index regressor_columns(Eigen::Index n,
                               Eigen::Index m,
                               Eigen::Index p,
                               RegressorUnknowns unknowns);

/// Folds every row of experiment's regression into acc (acc.cols() == regressor_columns(...)).
/// vec B is column-major (B(a, b) at a + n b), vec D likewise (D(c, b) at c + p b).
void fold_output_regression(const StateSpaceModel& model,
                            const Experiment& experiment,
                            RegressorUnknowns unknowns,
                            QrAccumulator& acc);
/// The same for experiment `experiment` of `source`, read chunk_samples at a time.
void fold_output_regression(const StateSpaceModel& model,
                            const SampleSource& source,
                            std::size_t experiment,
                            RegressorUnknowns unknowns,
                            QrAccumulator& acc,
                            Eigen::Index chunk_samples);

}  // namespace locoid::detail
