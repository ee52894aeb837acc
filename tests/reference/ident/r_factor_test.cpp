// The Hankel data and the R factor.
#include "reference/ident/r_factor.hpp"

#include <gtest/gtest.h>
#include <rapidcheck/gtest.h>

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

}  // namespace
}  // namespace locoid
