/// @file
/// The eigenvalues of a real square matrix, in one translation unit: Eigen's EigenSolver costs
/// about 14 s of compile time in every file that instantiates it, and the scores, the suite and
/// the tests all want the poles of A.
#pragma once

#include <Eigen/Core>

namespace locoid {

/// The eigenvalues of A (n x n; empty for n = 0), in EigenSolver's order (unsorted).
Eigen::VectorXcd eigenvalues(const Eigen::Ref<const Eigen::MatrixXd>& A);

}  // namespace locoid
