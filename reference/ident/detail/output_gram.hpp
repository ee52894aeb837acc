/// @file
/// The Gram matrix sum_t R_t^T R_t of the output regression of output_regressor.hpp, accumulated
/// from its structure instead of from its rows. Row block t of the regression is
///   R_t = [C W_t | kron(u_t^T, I_p) | y_t],   W_t = [A^t | dx_t/dvecB]   (n x (n + nm)),
/// so every block of R_t^T R_t is a product of n-sized quantities:
///   W^T (C^T C) W,  sum_t u_b W^T C^T,  W^T C^T y,  kron(sum u u^T, I_p),  sum y u^T,  sum y^T y.
/// That is O(n^2 (n + nm)) flops per sample instead of the O(p q^2) of folding the rows
/// (q = n + nm + pm + 1), about 30x fewer for the (n, m, p) = (10, 3, 24) chains. With C = Q F
/// (F upper trapezoidal, min(p, n) rows), W^T C^T C W = (F W)^T (F W); the rows F W_t of a chunk
/// of samples come from one GEMM of the chunk's first W and a short in-chunk convolution, and
/// their Gram from one dsyrk, so the work runs in the BLAS's level-3 kernels.
#pragma once

#include <Eigen/Core>
#include <cstddef>
#include <optional>

#include "reference/ident/detail/modal_gram.hpp"
#include "reference/ident/detail/output_regressor.hpp"
#include "reference/ident/sample_source.hpp"
#include "reference/ident/state_space.hpp"

namespace locoid::detail {

/// G = sum_t R_t^T R_t of every experiment of a source for one (A, C), q x q with q =
/// regressor_columns(n, m, p, unknowns), in the column order of fold_output_regression. Only
/// kX0BD and kX0BNoFeedthrough. The W parts come from the modal recursion (modal_gram.hpp)
/// where A has a well-conditioned eigenvector basis, else from the structured one.
class OutputRegressionGram {
 public:
  /// allow_modal = false: always the structured recursion (for comparing the two). Throws
  /// std::logic_error for kX0.
  OutputRegressionGram(const StateSpaceModel& model,
                       RegressorUnknowns unknowns,
                       bool allow_modal = true);
  /// The modal recursion in use, nullptr where the structured one is.
  const ModalRecursion* modal() const { return modal_ ? &*modal_ : nullptr; }
  /// Experiment `experiment` of `source`, read chunk_samples at a time: memory
  /// O(q^2 + (m+p) chunk) whatever the record's length.
  Eigen::MatrixXd operator()(const SampleSource& source,
                             std::size_t experiment,
                             Eigen::Index chunk_samples) const;

 private:
  StateSpaceModel model_;
  RegressorUnknowns unknowns_;
  std::optional<ModalRecursion> modal_;
};

}  // namespace locoid::detail
