// The two-step SVD, and the one from the Gram's eigen-decomposition, against the one-shot dgesdd.
#include "reference/ident/detail/lapack.hpp"

#include <gtest/gtest.h>
#include <rapidcheck/gtest.h>

#include <Eigen/QR>
#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <random>
#include <utility>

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

// Matrices whose spectra stress dbdsvdx: exact zeros (rank deficient, which zeroes entries of
// the bidiagonal and splits it) and singular values that agree to a few ulps (clusters, which
// make the index range IL..IU hold more values than asked before LAPACK trims them).
enum class Spectrum { kRandom, kRankDeficient, kClustered };

Eigen::MatrixXd with_spectrum(Eigen::Index rows,
                              Eigen::Index cols,
                              Spectrum kind,
                              std::uint32_t seed) {
  if (kind == Spectrum::kRandom) return random_matrix(rows, cols, seed);
  const Eigen::Index k = std::min(rows, cols);
  std::mt19937 rng(seed);
  Eigen::VectorXd sigma(k);
  if (kind == Spectrum::kRankDeficient) {
    const Eigen::Index rank = std::uniform_int_distribution<Eigen::Index>(0, k - 1)(rng);
    sigma.setZero();
    for (Eigen::Index i = 0; i < rank; ++i)
      sigma(i) = std::pow(10.0, -0.5 * static_cast<double>(i));
  } else {
    // Two or three clusters, each of values equal to within 4 ulps of their level.
    std::uniform_int_distribution<int> ulps(0, 4);
    for (Eigen::Index i = 0; i < k; ++i) {
      const double level = i < k / 3 ? 1.0 : (i < 2 * k / 3 ? 1e-3 : 1e-8);
      sigma(i) = level * (1 + ulps(rng) * std::numeric_limits<double>::epsilon());
    }
    std::sort(sigma.data(), sigma.data() + k, std::greater<>());
  }
  // Haar-like orthonormal bases from the QR of Gaussian matrices.
  const Eigen::MatrixXd Q1 =
      Eigen::HouseholderQR<Eigen::MatrixXd>(random_matrix(rows, k, seed + 1)).householderQ() *
      Eigen::MatrixXd::Identity(rows, k);
  const Eigen::MatrixXd Q2 =
      Eigen::HouseholderQR<Eigen::MatrixXd>(random_matrix(cols, k, seed + 2)).householderQ() *
      Eigen::MatrixXd::Identity(cols, k);
  return Q1 * sigma.asDiagonal() * Q2.transpose();
}

// A matrix of any shape (up to 40 x 40) and spectrum, how many leading vectors to ask of it, and
// its SVD by dgesdd.
struct AnySpectrum {
  Eigen::MatrixXd A;
  Eigen::Index k;
  detail::LeftSvd full;
  double scale;  // sigma_1, or the least positive double for A = 0
};

AnySpectrum any_spectrum() {
  const Eigen::Index rows = *rc::gen::inRange(1, 40), cols = *rc::gen::inRange(1, 40);
  const Eigen::Index k = *rc::gen::inRange<Eigen::Index>(1, std::min(rows, cols) + 1);
  const auto kind =
      *rc::gen::element(Spectrum::kRandom, Spectrum::kRankDeficient, Spectrum::kClustered);
  Eigen::MatrixXd A = with_spectrum(rows, cols, kind, *rc::gen::arbitrary<std::uint32_t>());
  detail::LeftSvd full = detail::left_svd(A);
  const double scale = std::max(full.sigma(0), std::numeric_limits<double>::min());
  return {std::move(A), k, std::move(full), scale};
}

// U holds k orthonormal left singular vectors of p.A for the leading `sigma` (A A^T U = U
// diag(sigma^2)); where `separated`, they span dgesdd's leading subspace.
void check_leading_vectors(const AnySpectrum& p,
                           const Eigen::MatrixXd& U,
                           const Eigen::VectorXd& sigma,
                           bool separated) {
  RC_ASSERT(U.rows() == p.A.rows());
  RC_ASSERT(U.cols() == p.k);
  RC_ASSERT((U.transpose() * U - Eigen::MatrixXd::Identity(p.k, p.k)).norm() <= kTolerance);
  const Eigen::VectorXd s2 = sigma.head(p.k).array().square();
  RC_ASSERT((p.A * (p.A.transpose() * U) - U * s2.asDiagonal()).norm() <=
            kTolerance * p.scale * p.scale);
  if (separated) {
    const Eigen::MatrixXd Uf = p.full.U.leftCols(p.k);
    RC_ASSERT((U * U.transpose() - Uf * Uf.transpose()).norm() <= 1e-6);
  }
}

// Any shape and spectrum: the singular values agree with dgesdd's, the k vectors are orthonormal
// left singular vectors, and where sigma_k is separated from sigma_{k+1} they span dgesdd's
// leading subspace. Run under ASan (CI) or valgrind, this also checks that dbdsvdx stays inside
// its Z buffer: it writes up to N + 1 columns on these spectra.
RC_GTEST_PROP(LeadingSvd, MatchesDgesddOnAnySpectrum, ()) {
  const AnySpectrum p = any_spectrum();
  const detail::LeadingSvd two_step(p.A);
  RC_ASSERT((two_step.sigma() - p.full.sigma).norm() <= kTolerance * p.scale);
  const double next = p.k < p.full.sigma.size() ? p.full.sigma(p.k) : 0.0;
  check_leading_vectors(p,
                        two_step.leading_left_vectors(p.k),
                        two_step.sigma(),
                        p.full.sigma(p.k - 1) - next > 1e-3 * p.scale);
}

// The Gram's eigen-decomposition on the same shapes and spectra: a backward-stable eigen-solver
// of A A^T, so sigma^2 agrees with dgesdd's to ~eps sigma_1^2 (not sigma to ~eps sigma_1: the
// trailing values of a rank-deficient A come out near sqrt(eps) sigma_1), and where sigma_k^2 is
// separated from sigma_{k+1}^2 the vectors span dgesdd's leading subspace.
RC_GTEST_PROP(GramLeadingSvd, MatchesDgesddSquaredOnAnySpectrum, ()) {
  const AnySpectrum p = any_spectrum();
  const detail::GramLeadingSvd gram(p.A);
  const Eigen::ArrayXd squared = p.full.sigma.array().square();
  RC_ASSERT(gram.sigma().size() == p.full.sigma.size());
  RC_ASSERT((gram.sigma().array().square() - squared).matrix().norm() <=
            kTolerance * p.scale * p.scale);
  const double next = p.k < squared.size() ? squared(p.k) : 0.0;
  check_leading_vectors(p,
                        gram.leading_left_vectors(p.k),
                        gram.sigma(),
                        squared(p.k - 1) - next > 1e-3 * p.scale * p.scale);
}

TEST(GramLeadingSvd, RejectsMoreVectorsThanSingularValues) {
  const detail::GramLeadingSvd svd(random_matrix(5, 3, 1));
  EXPECT_EQ(svd.sigma().size(), 3);
  EXPECT_THROW(svd.leading_left_vectors(4), std::logic_error);
  EXPECT_THROW(svd.leading_left_vectors(0), std::logic_error);
}

TEST(LeadingSvd, RejectsMoreVectorsThanSingularValues) {
  const detail::LeadingSvd svd(random_matrix(3, 5, 1));
  EXPECT_THROW(svd.leading_left_vectors(4), std::logic_error);
  EXPECT_THROW(svd.leading_left_vectors(0), std::logic_error);
}

}  // namespace
}  // namespace locoid
