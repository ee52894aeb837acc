/// @file
/// The one place that calls LAPACK (through LAPACKE). Every call checks `info`: a negative info is
/// a bug in locoid and throws std::logic_error; a positive one is a numerical outcome and is
/// returned to the caller to report. Eigen's LAPACKE bridge is not used: it drops info.
#pragma once

#include <Eigen/Core>

namespace locoid::detail {

/// Overwrites A (rows x cols, rows >= cols) by its QR factorization with dgeqrf and returns the
/// cols x cols upper-triangular R (not sign normalized). Not rank revealing.
Eigen::MatrixXd qr_r(Eigen::MatrixXd& A);

/// Thin SVD by dgesdd: A = U diag(sigma) V^T. Only U and sigma are returned (V is not needed).
struct LeftSvd {
  Eigen::MatrixXd U;      ///< rows x min(rows, cols)
  Eigen::VectorXd sigma;  ///< decreasing, min(rows, cols)
};

/// Throws std::runtime_error if the SVD did not converge (dgesdd info > 0).
LeftSvd left_svd(Eigen::MatrixXd A);

}  // namespace locoid::detail
