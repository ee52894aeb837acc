#include "reference/ident/lapack.hpp"

#include <lapacke.h>

#include <stdexcept>
#include <string>

namespace locoid::detail {
namespace {

void check_argument(lapack_int info, const char* routine) {
  if (info < 0)
    throw std::logic_error(std::string("LAPACKE_") + routine + ": argument " +
                           std::to_string(-info) + " is invalid (bug in locoid)");
}

}  // namespace

Eigen::MatrixXd qr_r(Eigen::MatrixXd& A) {
  const auto rows = static_cast<lapack_int>(A.rows());
  const auto cols = static_cast<lapack_int>(A.cols());
  if (rows < cols) throw std::logic_error("qr_r: needs rows >= cols (bug in locoid)");
  Eigen::VectorXd tau(cols);
  const lapack_int info = LAPACKE_dgeqrf(LAPACK_COL_MAJOR, rows, cols, A.data(), rows, tau.data());
  check_argument(info, "dgeqrf");
  return A.topRows(cols).triangularView<Eigen::Upper>();
}

LeftSvd left_svd(Eigen::MatrixXd A) {
  const auto rows = static_cast<lapack_int>(A.rows());
  const auto cols = static_cast<lapack_int>(A.cols());
  const lapack_int k = std::min(rows, cols);
  LeftSvd out{Eigen::MatrixXd(rows, k), Eigen::VectorXd(k)};
  Eigen::MatrixXd VT(k, cols);
  const lapack_int info = LAPACKE_dgesdd(LAPACK_COL_MAJOR,
                                         'S',
                                         rows,
                                         cols,
                                         A.data(),
                                         rows,
                                         out.sigma.data(),
                                         out.U.data(),
                                         rows,
                                         VT.data(),
                                         k);
  check_argument(info, "dgesdd");
  if (info > 0)
    throw std::runtime_error("SVD did not converge (LAPACK dgesdd info " + std::to_string(info) +
                             ")");
  return out;
}

}  // namespace locoid::detail
