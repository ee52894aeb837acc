#include "reference/ident/eigenvalues.hpp"

#include <Eigen/Eigenvalues>

namespace locoid {

Eigen::VectorXcd eigenvalues(const Eigen::Ref<const Eigen::MatrixXd>& A) {
  if (A.rows() == 0) return Eigen::VectorXcd(0);
  return Eigen::EigenSolver<Eigen::MatrixXd>(A, false).eigenvalues();
}

EigenDecomposition eigen_decomposition(const Eigen::Ref<const Eigen::MatrixXd>& A) {
  EigenDecomposition out;
  if (A.rows() == 0) return out;
  const Eigen::EigenSolver<Eigen::MatrixXd> solver(A);
  out.converged = solver.info() == Eigen::Success;
  out.values = solver.eigenvalues();
  out.vectors = solver.eigenvectors();
  return out;
}

}  // namespace locoid
