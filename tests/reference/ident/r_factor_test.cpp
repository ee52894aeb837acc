// The Hankel data and the R factor.
#include "reference/ident/r_factor.hpp"

#include <gtest/gtest.h>
#include <rapidcheck/gtest.h>

#include <Eigen/SVD>

#include "reference/ident/detail/hankel_gram.hpp"
#include "reference/ident/hankel.hpp"
#include "tests/reference/ident/test_systems.hpp"

namespace locoid {
namespace {

TEST(Hankel, ColumnsNeverSpanTwoExperiments) {
  // Sample values encode (experiment, time) so every entry of H^T can be traced back.
  const Eigen::Index s = 3;
  std::vector<Experiment> data;
  for (int j = 0; j < 2; ++j) {
    const Eigen::Index N = 10 + j;
    Experiment e{Eigen::MatrixXd(1, N), Eigen::MatrixXd(1, N)};
    for (Eigen::Index t = 0; t < N; ++t) {
      e.u(0, t) = 1000 * j + t;
      e.y(0, t) = -(1000 * j + t);
    }
    data.push_back(e);
  }
  const Eigen::MatrixXd Ht = stacked_hankel_transposed(data, s);
  ASSERT_EQ(Ht.rows(), (10 - 6 + 1) + (11 - 6 + 1));
  ASSERT_EQ(Ht.cols(), 2 * s * 2);
  Eigen::Index row = 0;
  for (int j = 0; j < 2; ++j) {
    for (Eigen::Index k = 0; k < data[j].samples() - 2 * s + 1; ++k, ++row) {
      for (Eigen::Index i = 0; i < s; ++i) {
        EXPECT_EQ(Ht(row, i), 1000 * j + k + s + i);             // U_f
        EXPECT_EQ(Ht(row, s + i), 1000 * j + k + i);             // U_p
        EXPECT_EQ(Ht(row, 2 * s + i), -(1000 * j + k + i));      // Y_p
        EXPECT_EQ(Ht(row, 3 * s + i), -(1000 * j + k + s + i));  // Y_f
      }
    }
  }
}

RC_GTEST_PROP(RFactorProperty, ReproducesTheGramMatrixWithNonNegativeDiagonal, ()) {
  const int m = *rc::gen::inRange(1, 3), p = *rc::gen::inRange(1, 4), s = *rc::gen::inRange(2, 6);
  const auto seed = *rc::gen::arbitrary<std::uint32_t>();
  const testing::Case c = testing::make_case(seed, 2, m, p, 3, 120);
  const RFactor rf = r_factor(c.data.experiments, s, RFactorStrategy::kDenseQr);
  const Eigen::MatrixXd Ht = stacked_hankel_transposed(c.data.experiments, s);
  const Eigen::MatrixXd gram = Ht.transpose() * Ht;
  RC_ASSERT((rf.L * rf.L.transpose() - gram).norm() <= 1e-12 * gram.norm());
  RC_ASSERT(rf.L.isLowerTriangular(0.0));
  RC_ASSERT((rf.L.diagonal().array() >= 0).all());
}

RC_GTEST_PROP(HankelGramProperty, EqualsTheProductOfTheStackedHankelMatrix, ()) {
  const int m = *rc::gen::inRange(0, 3), p = *rc::gen::inRange(1, 4), s = *rc::gen::inRange(2, 6);
  const int experiments = *rc::gen::inRange(1, 5), threads = *rc::gen::inRange(1, 4);
  const auto seed = *rc::gen::arbitrary<std::uint32_t>();
  // Unequal lengths (make_case draws N_j in [N, N + 200]), from twice the shortest allowed.
  const int N = *rc::gen::inRange(4 * s, 12 * s);
  const testing::Case c = testing::make_case(seed, 2, m, p, experiments, N, 20.0);
  const Eigen::MatrixXd Ht = stacked_hankel_transposed(c.data.experiments, s);
  const Eigen::MatrixXd expected = Ht.transpose() * Ht;
  const Eigen::MatrixXd got = detail::hankel_gram(c.data.experiments, s, threads);
  // The same sums of products in another order: rounding of ~K eps relative to ||H||^2.
  RC_ASSERT((got - expected).norm() <= 1e-12 * expected.norm());
}

// The lagged correlations run in blocks of 64 windows: records one window short of a block, exactly
// one, one over, two and one over, and a single window, all in one sum.
TEST(HankelGram, EqualsTheStackedProductAcrossTheBlocksOfWindows) {
  const Eigen::Index s = 3;
  testing::Case c = testing::make_case(17, 2, 2, 3, 5, 200, 20.0);
  const Eigen::Index windows[] = {63, 64, 65, 129, 1};
  for (std::size_t j = 0; j < c.data.experiments.size(); ++j) {
    Experiment& e = c.data.experiments[j];
    const Eigen::Index N = windows[j] + 2 * s - 1;
    e = Experiment{e.u.leftCols(N), e.y.leftCols(N)};
  }
  const Eigen::MatrixXd Ht = stacked_hankel_transposed(c.data.experiments, s);
  const Eigen::MatrixXd expected = Ht.transpose() * Ht;
  EXPECT_LE((detail::hankel_gram(c.data.experiments, s) - expected).norm(),
            1e-13 * expected.norm());
}

// Well-conditioned data (20 dB output noise keeps H full rank): every strategy gives the same L.
// The Gram path squares cond(H) (~1e2 here), so agreement is ~eps cond(H)^2 ~ 1e-12; 1e-10 is the
// issue's bound and leaves a margin.
struct StrategyCase {
  RFactorStrategy strategy;
  int threads;
};
class RFactorStrategyTest : public ::testing::TestWithParam<StrategyCase> {};

TEST_P(RFactorStrategyTest, AgreesWithDenseQrOnWellConditionedData) {
  const testing::Case c = testing::make_case(51, 4, 2, 5, 6, 2500, 20.0);
  const Eigen::Index s = 6;
  const RFactor dense = r_factor(c.data.experiments, s, RFactorStrategy::kDenseQr);
  const RFactor other = r_factor(c.data.experiments, s, GetParam().strategy, GetParam().threads);
  EXPECT_TRUE(other.note.empty()) << other.note;
  EXPECT_LT((other.L - dense.L).norm() / dense.L.norm(), 1e-10);
  EXPECT_TRUE(other.L.isLowerTriangular(0.0));
}

INSTANTIATE_TEST_SUITE_P(Strategies,
                         RFactorStrategyTest,
                         ::testing::Values(StrategyCase{RFactorStrategy::kStream, 1},
                                           StrategyCase{RFactorStrategy::kStream, 2},
                                           StrategyCase{RFactorStrategy::kGram, 1},
                                           StrategyCase{RFactorStrategy::kGram, 2},
                                           StrategyCase{RFactorStrategy::kAuto, 1},
                                           StrategyCase{RFactorStrategy::kAuto, 2}));

TEST(RFactor, GramFallsBackToStreamOnExactDataAndSaysSo) {
  // Noise-free outputs of an order-3 system: the Y rows of H are linearly dependent, so H H^T is
  // singular and its Cholesky factor would be garbage.
  const testing::Case c = testing::make_case(52, 3, 1, 2, 4, 400);
  const RFactor gram = r_factor(c.data.experiments, 6, RFactorStrategy::kAuto);
  EXPECT_EQ(gram.used, RFactorStrategy::kStream);
  EXPECT_NE(gram.note.find("fell back to stream"), std::string::npos) << gram.note;
  const RFactor dense = r_factor(c.data.experiments, 6, RFactorStrategy::kDenseQr);
  // Compare only the input and past blocks' Gram: L L^T is what all factors share exactly.
  EXPECT_LT((gram.L * gram.L.transpose() - dense.L * dense.L.transpose()).norm() /
                (dense.L * dense.L.transpose()).norm(),
            1e-13);
}

// Noise-free data: H has rank 2sm + n of r = 2s(m + p). The qr fold stops once a chunk's
// remaining columns are at rounding level, so its factor reproduces H H^T as the full fold does
// (the dropped part changes L L^T by its square, ~1e-24 of ||H||^2) and gives the same singular
// values of L32 down to the noise-free case's rounding floor.
TEST(RFactor, QrDropsTheRankDeficientColumnsOfExactData) {
  const testing::Case c = testing::make_case(54, 3, 2, 4, 3, 600);
  const Eigen::Index s = 8, m = 2, p = 4, r = 2 * s * (m + p);
  const Eigen::MatrixXd Ht = stacked_hankel_transposed(c.data.experiments, s);
  const RFactor qr = r_factor(c.data.experiments, s, RFactorStrategy::kDenseQr);
  const RFactor stream = r_factor(c.data.experiments, s, RFactorStrategy::kStream);
  const Eigen::MatrixXd gram = Ht.transpose() * Ht;
  EXPECT_LT((qr.L * qr.L.transpose() - gram).norm(), 1e-13 * gram.norm());
  EXPECT_TRUE(qr.L.isLowerTriangular(0.0));
  // Columns past the first 64-column panel that holds rank 2sm + n = 35 were never folded: the
  // trailing diagonal is exactly zero, where the full fold leaves rounding noise.
  EXPECT_EQ(qr.L.diagonal().tail(r - 64).cwiseAbs().maxCoeff(), 0.0);
  EXPECT_GT(stream.L.diagonal().tail(r - 64).cwiseAbs().maxCoeff(), 0.0);
  const Eigen::Index yf = 2 * s * m + s * p;
  const Eigen::JacobiSVD<Eigen::MatrixXd> a(qr.L.block(yf, s * m, s * p, s * (m + p)));
  const Eigen::JacobiSVD<Eigen::MatrixXd> b(stream.L.block(yf, s * m, s * p, s * (m + p)));
  const double sigma1 = b.singularValues()(0);
  EXPECT_LT((a.singularValues() - b.singularValues()).cwiseAbs().maxCoeff(), 1e-12 * sigma1);
  EXPECT_GT(a.singularValues()(2), 1e-6 * sigma1);  // the order-3 signal itself
}

// With noise every column carries data: the qr fold folds all of it, as stream does.
TEST(RFactor, QrFoldsNoisyDataWhole) {
  const testing::Case c = testing::make_case(55, 3, 2, 4, 3, 600, 60.0);
  const RFactor qr = r_factor(c.data.experiments, 8, RFactorStrategy::kDenseQr);
  const RFactor stream = r_factor(c.data.experiments, 8, RFactorStrategy::kStream);
  EXPECT_LT((qr.L - stream.L).norm() / stream.L.norm(), 1e-13);
  EXPECT_GT(qr.L.diagonal().minCoeff(), 0.0);
}

TEST(RFactor, StreamSplitsLongExperimentsIntoChunks) {
  // One record longer than a chunk (2048 windows) and a thread count above the chunk count.
  const testing::Case c = testing::make_case(53, 2, 1, 1, 1, 5000, 30.0);
  const RFactor dense = r_factor(c.data.experiments, 4, RFactorStrategy::kDenseQr);
  const RFactor stream = r_factor(c.data.experiments, 4, RFactorStrategy::kStream, 8);
  EXPECT_LT((stream.L - dense.L).norm() / dense.L.norm(), 1e-12);
}

}  // namespace
}  // namespace locoid
