#include "reference/ident/detail/least_squares.hpp"

#include <Eigen/QR>
#include <Eigen/SVD>
#include <limits>

#include "reference/ident/detail/lapack.hpp"

namespace locoid::detail {

LeastSquares solve_triangular_least_squares(const Eigen::Ref<const Eigen::MatrixXd>& R,
                                            const Eigen::Ref<const Eigen::MatrixXd>& rhs) {
  LeastSquares out;
  if (!R.allFinite() || !rhs.allFinite()) {
    // An overflowed regression (see QrAccumulator::add_rows) has no solution to report.
    out.solution =
        Eigen::MatrixXd::Constant(R.cols(), rhs.cols(), std::numeric_limits<double>::quiet_NaN());
    out.condition = std::numeric_limits<double>::infinity();
    return out;
  }
  if (R.cols() == 0) {
    out.solution = Eigen::MatrixXd(0, rhs.cols());
    out.condition = 1;
    return out;
  }
  Eigen::JacobiSVD<Eigen::MatrixXd> svd(R, Eigen::ComputeFullU | Eigen::ComputeFullV);
  const Eigen::VectorXd& sigma = svd.singularValues();
  const double cutoff =
      static_cast<double>(R.cols()) * std::numeric_limits<double>::epsilon() * sigma(0);
  svd.setThreshold(cutoff > 0 ? cutoff / sigma(0) : 0.0);
  const double smallest = sigma(sigma.size() - 1);
  out.condition = smallest > cutoff && smallest > 0 ? sigma(0) / smallest
                                                    : std::numeric_limits<double>::infinity();
  out.solution = svd.solve(rhs);
  return out;
}

LeastSquares solve_least_squares(const Eigen::Ref<const Eigen::MatrixXd>& M,
                                 const Eigen::Ref<const Eigen::MatrixXd>& rhs) {
  // [M rhs] = Q [R z; 0 e]: the problem reduces to R X = z, whose SVD gives the condition.
  Eigen::MatrixXd augmented(M.rows(), M.cols() + rhs.cols());
  augmented << M, rhs;
  Eigen::HouseholderQR<Eigen::MatrixXd> qr(augmented);
  const Eigen::Index n = M.cols();
  const Eigen::MatrixXd R =
      qr.matrixQR().topRows(std::min(M.rows(), n + rhs.cols())).triangularView<Eigen::Upper>();
  const Eigen::Index k = std::min<Eigen::Index>(R.rows(), n);
  Eigen::MatrixXd Rn = Eigen::MatrixXd::Zero(n, n);
  Eigen::MatrixXd z = Eigen::MatrixXd::Zero(n, rhs.cols());
  Rn.topRows(k) = R.topLeftCorner(k, n);
  z.topRows(k) = R.topRightCorner(k, rhs.cols());
  return solve_triangular_least_squares(Rn, z);
}

QrAccumulator::QrAccumulator(Eigen::Index cols) : R_(Eigen::MatrixXd::Zero(cols, cols)) {}

void QrAccumulator::add_rows(const Eigen::Ref<const Eigen::MatrixXd>& rows) {
  if (rows.rows() == 0 || !R_.allFinite()) return;
  if (!rows.allFinite()) {
    // The regressors C A^t of an unstable A overflow on long records: the factor becomes NaN,
    // which the solvers report as an infinite condition number (not a LAPACK call on NaN).
    R_.setConstant(std::numeric_limits<double>::quiet_NaN());
    return;
  }
  Eigen::MatrixXd stacked(R_.rows() + rows.rows(), R_.cols());
  stacked << R_, rows;
  R_ = qr_r(stacked);
}

}  // namespace locoid::detail
