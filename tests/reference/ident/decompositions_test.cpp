// eigen_decomposition, singular_values and column_space_basis against matrices whose answers are
// known in closed form.
#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <numbers>

#include "reference/ident/eigenvalues.hpp"
#include "reference/ident/singular_values.hpp"

namespace locoid {
namespace {

TEST(EigenDecomposition, ARotationHasItsConjugatePairAndAV_EqualsVLambda) {
  const double w = 0.3;
  Eigen::MatrixXd A(3, 3);
  A << 0.9 * std::cos(w), -0.9 * std::sin(w), 0,  //
      0.9 * std::sin(w), 0.9 * std::cos(w), 0,    //
      0, 0, 0.5;
  const EigenDecomposition e = eigen_decomposition(A);
  ASSERT_TRUE(e.converged);
  ASSERT_EQ(e.values.size(), 3);
  // 1e-14: a few eps of |A| = 0.9 after the QR iteration's rotations.
  EXPECT_NEAR((A.cast<std::complex<double>>() * e.vectors -
               e.vectors * e.values.asDiagonal().toDenseMatrix())
                  .norm(),
              0.0,
              1e-14);
  EXPECT_NEAR((e.values - eigenvalues(A)).norm(), 0.0, 0.0);  // the same solver, the same order
  int pairs = 0;
  for (const std::complex<double> z : e.values)
    if (std::abs(z.imag()) > 0) {
      ++pairs;
      EXPECT_NEAR(std::abs(z), 0.9, 1e-14);
      EXPECT_NEAR(std::abs(std::arg(z)), w, 1e-14);
    }
  EXPECT_EQ(pairs, 2);
  EXPECT_EQ(eigen_decomposition(Eigen::MatrixXd(0, 0)).values.size(), 0);
}

TEST(SingularValues, RealAndComplexMatricesOfKnownSpectrum) {
  // H diag(3, 2, 1e-9) P^T with a Householder reflector H = I - 2 v v^T / v^T v (orthogonal) and a
  // permutation P: the Jacobi SVD keeps the small one to high relative accuracy (Demmel & Veselic
  // 1992).
  const Eigen::Vector4d v(1, -2, 0.5, 3);
  const Eigen::MatrixXd Q =
      (Eigen::Matrix4d::Identity() - 2 * v * v.transpose() / v.squaredNorm()).leftCols(3);
  Eigen::Vector3d s(3, 2, 1e-9);
  Eigen::MatrixXd P(3, 3);
  P << 0, 1, 0, 0, 0, 1, 1, 0, 0;
  const Eigen::MatrixXd M = Q * s.asDiagonal() * P.transpose();
  const Eigen::VectorXd sv = singular_values(M);
  ASSERT_EQ(sv.size(), 3);
  EXPECT_NEAR(sv(0), 3, 1e-14);
  EXPECT_NEAR(sv(1), 2, 1e-14);
  EXPECT_NEAR(sv(2) / 1e-9, 1, 1e-6);
  const std::complex<double> i(0, 1);
  const Eigen::MatrixXcd U = std::exp(i * 0.7) * M.cast<std::complex<double>>();
  EXPECT_NEAR((singular_values(U) - sv).norm(), 0.0, 1e-14);  // a unit phase changes nothing
  EXPECT_EQ(singular_values(Eigen::MatrixXd(0, 5)).size(), 0);
}

TEST(ColumnSpaceBasis, HasTheNumericalRankAndSpansTheColumns) {
  Eigen::MatrixXd M(5, 3);
  M.col(0) = Eigen::VectorXd::LinSpaced(5, 1, 5);
  M.col(1) = Eigen::VectorXd::Ones(5);
  M.col(2) = 2 * M.col(0) - 3 * M.col(1);  // rank 2
  const Eigen::MatrixXd B = column_space_basis(M);
  ASSERT_EQ(B.cols(), 2);
  EXPECT_NEAR((B.transpose() * B - Eigen::MatrixXd::Identity(2, 2)).norm(), 0.0, 1e-14);
  // 1e-13: the projection residual of exact columns of size ~10, a few eps of each.
  EXPECT_NEAR((M - B * (B.transpose() * M)).norm(), 0.0, 1e-13);
  EXPECT_EQ(column_space_basis(Eigen::MatrixXd::Zero(4, 2)).cols(), 0);
  EXPECT_EQ(column_space_basis(Eigen::MatrixXd(4, 0)).rows(), 4);
}

}  // namespace
}  // namespace locoid
