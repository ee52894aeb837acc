#include "reference/ident/eigenvalues.hpp"

#include <Eigen/Eigenvalues>

namespace locoid {

Eigen::VectorXcd eigenvalues(const Eigen::Ref<const Eigen::MatrixXd>& A) {
  if (A.rows() == 0) return Eigen::VectorXcd(0);
  return Eigen::EigenSolver<Eigen::MatrixXd>(A, false).eigenvalues();
}

}  // namespace locoid
