#include "reference/ident/singular_values.hpp"

#include <Eigen/SVD>
#include <algorithm>
#include <limits>

namespace locoid {

Eigen::VectorXd singular_values(const Eigen::Ref<const Eigen::MatrixXd>& M) {
  if (M.size() == 0) return Eigen::VectorXd(0);
  return Eigen::JacobiSVD<Eigen::MatrixXd>(M).singularValues();
}

Eigen::VectorXd singular_values(const Eigen::Ref<const Eigen::MatrixXcd>& M) {
  if (M.size() == 0) return Eigen::VectorXd(0);
  return Eigen::JacobiSVD<Eigen::MatrixXcd>(M).singularValues();
}

Eigen::MatrixXd column_space_basis(const Eigen::Ref<const Eigen::MatrixXd>& M) {
  if (M.size() == 0) return Eigen::MatrixXd(M.rows(), 0);
  const Eigen::JacobiSVD<Eigen::MatrixXd> svd(M, Eigen::ComputeThinU);
  const Eigen::VectorXd& sv = svd.singularValues();
  const double tol = static_cast<double>(std::max(M.rows(), M.cols())) *
                     std::numeric_limits<double>::epsilon() * sv(0);
  Eigen::Index rank = 0;
  while (rank < sv.size() && sv(rank) > tol) ++rank;
  return svd.matrixU().leftCols(rank);
}

}  // namespace locoid
