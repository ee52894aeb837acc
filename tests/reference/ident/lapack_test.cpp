// The two-step SVD against the one-shot dgesdd.
#include "reference/ident/detail/lapack.hpp"

#include <gtest/gtest.h>
#include <rapidcheck/gtest.h>

#include <random>

namespace locoid {
namespace {

Eigen::MatrixXd random_matrix(Eigen::Index rows, Eigen::Index cols, std::uint32_t seed) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> normal;
  Eigen::MatrixXd M(rows, cols);
  for (Eigen::Index j = 0; j < cols; ++j)
    for (Eigen::Index i = 0; i < rows; ++i) M(i, j) = normal(rng);
  return M;
}

// Both are backward stable SVDs of the same matrix: singular values agree to ~eps ||A|| and the
// leading subspaces to ~eps ||A|| / gap; random Gaussian matrices have gaps of O(1) relative.
constexpr double kTolerance = 1e-10;

RC_GTEST_PROP(LeadingSvd, MatchesDgesddValuesAndLeadingSubspace, ()) {
  const Eigen::Index rows = *rc::gen::inRange(1, 40), cols = *rc::gen::inRange(1, 40);
  const Eigen::Index k = *rc::gen::inRange<Eigen::Index>(1, std::min(rows, cols) + 1);
  const Eigen::MatrixXd A = random_matrix(rows, cols, *rc::gen::arbitrary<std::uint32_t>());
  const detail::LeftSvd full = detail::left_svd(A);
  const detail::LeadingSvd two_step(A);
  RC_ASSERT((two_step.sigma() - full.sigma).norm() <= kTolerance * full.sigma(0));
  const Eigen::MatrixXd U = two_step.leading_left_vectors(k);
  RC_ASSERT(U.rows() == rows);
  RC_ASSERT(U.cols() == k);
  // Orthonormal, and U_full(:, 0:k)^T U is a signed identity.
  RC_ASSERT((U.transpose() * U - Eigen::MatrixXd::Identity(k, k)).norm() <= kTolerance);
  const Eigen::MatrixXd overlap = full.U.leftCols(k).transpose() * U;
  RC_ASSERT((overlap.cwiseAbs() - Eigen::MatrixXd::Identity(k, k)).norm() <= 1e-6);
}

TEST(LeadingSvd, RejectsMoreVectorsThanSingularValues) {
  const detail::LeadingSvd svd(random_matrix(3, 5, 1));
  EXPECT_THROW(svd.leading_left_vectors(4), std::logic_error);
  EXPECT_THROW(svd.leading_left_vectors(0), std::logic_error);
}

}  // namespace
}  // namespace locoid
