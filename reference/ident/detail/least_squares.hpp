/// @file
/// Small least-squares solves with a condition estimate, shared by the A/C, B/D and x0 steps.
#pragma once

#include <Eigen/Core>

namespace locoid::detail {

struct LeastSquares {
  Eigen::MatrixXd solution;
  double condition = 0;  ///< 2-norm condition number of the regressor (inf if rank deficient)
};

/// argmin ||M X - rhs||_F. M is tall (rows >= cols). Uses the SVD of M's triangular factor, so the
/// solution is the minimum-norm one when M is rank deficient (singular values below
/// cols * eps * sigma_max are dropped).
LeastSquares solve_least_squares(const Eigen::Ref<const Eigen::MatrixXd>& M,
                                 const Eigen::Ref<const Eigen::MatrixXd>& rhs);

/// The same for a square upper-triangular R (a QR-compressed problem): argmin ||R X - rhs||.
/// A non-finite R or rhs gives a NaN solution with an infinite condition number.
LeastSquares solve_triangular_least_squares(const Eigen::Ref<const Eigen::MatrixXd>& R,
                                            const Eigen::Ref<const Eigen::MatrixXd>& rhs);

/// Accumulates the triangular factor of a tall regression [M | rhs] one block of rows at a time,
/// so that memory stays O(cols^2 + block rows * cols) however many rows there are.
class QrAccumulator {
 public:
  explicit QrAccumulator(Eigen::Index cols);
  /// Folds rows (any count, cols() columns) into R: R_new^T R_new = R^T R + rows^T rows.
  /// Rows with a NaN or Inf turn R into NaN for good (the regression overflowed).
  void add_rows(const Eigen::Ref<const Eigen::MatrixXd>& rows);
  /// The cols x cols upper-triangular factor so far (zero rows where fewer rows were added).
  const Eigen::MatrixXd& r() const { return R_; }
  Eigen::Index cols() const { return R_.cols(); }

 private:
  Eigen::MatrixXd R_;
};

}  // namespace locoid::detail
