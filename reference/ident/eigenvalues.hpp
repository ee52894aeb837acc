/// @file
/// The eigenvalues (and eigenvectors) of a real square matrix, in one translation unit: Eigen's
/// EigenSolver costs about 14 s of compile time in every file that instantiates it, and the
/// scores, the gait oscillator, the suite and the tests all want the poles of A.
#pragma once

#include <Eigen/Core>

namespace locoid {

/// The eigenvalues of A (n x n; empty for n = 0), in EigenSolver's order (unsorted).
Eigen::VectorXcd eigenvalues(const Eigen::Ref<const Eigen::MatrixXd>& A);

/// A V = V diag(values), column k of `vectors` normalized to unit length, values in eigenvalues()'
/// order. `converged` is false when the QR iteration did not converge; values and vectors are then
/// not to be used.
struct EigenDecomposition {
  Eigen::VectorXcd values;
  Eigen::MatrixXcd vectors;
  bool converged = true;
};

EigenDecomposition eigen_decomposition(const Eigen::Ref<const Eigen::MatrixXd>& A);

}  // namespace locoid
