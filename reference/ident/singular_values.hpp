/// @file
/// Singular values and a column-space basis by one-sided Jacobi SVD (Eigen's JacobiSVD: high
/// relative accuracy for the small singular values the scores and tests look at), in one
/// translation unit: JacobiSVD costs 10-20 s of compile time in every file that instantiates it,
/// twice that for the complex one.
#pragma once

#include <Eigen/Core>

namespace locoid {

/// sigma_1 >= ... >= sigma_min(rows, cols) of M; empty when M is.
Eigen::VectorXd singular_values(const Eigen::Ref<const Eigen::MatrixXd>& M);
Eigen::VectorXd singular_values(const Eigen::Ref<const Eigen::MatrixXcd>& M);

/// Orthonormal basis of the column space of M: the left singular vectors of the numerical rank,
/// the singular values above max(rows, cols) eps sigma_1 (the rule of MATLAB's rank and orth).
/// rows x 0 when M is empty or zero.
Eigen::MatrixXd column_space_basis(const Eigen::Ref<const Eigen::MatrixXd>& M);

}  // namespace locoid
