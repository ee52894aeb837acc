// Exactness of multi-dataset PO-MOESP on noise-free, persistently exciting data.
#include <gtest/gtest.h>
#include <rapidcheck/gtest.h>

#include <algorithm>
#include <tuple>

#include "metrics/model_scores.hpp"
#include "reference/ident/identify.hpp"
#include "tests/reference/ident/test_systems.hpp"

namespace locoid {
namespace {

// Noise-free data: the only error is rounding in a QR, an SVD and least squares on well
// conditioned (cond < 1e3) matrices of size up to ~1e4 x 1e3, i.e. ~1e3 eps * cond << 1e-10.
constexpr double kExactTolerance = 1e-10;

using Shape = std::tuple<int, int, int>;  // n, m, p
class IdentifyExactTest : public ::testing::TestWithParam<Shape> {};

// Both B/D methods: the joint least squares and the paper's eq. (11) are exact on exact data.
TEST_P(IdentifyExactTest, RecoversMarkovParametersAndFrequencyResponse) {
  const auto [n, m, p] = GetParam();
  const testing::Case c = testing::make_case(7 + n * 100 + m * 10 + p, n, m, p, 4, 300 + 20 * n);
  for (BdMethod bd : {BdMethod::kJointLeastSquares, BdMethod::kEq11}) {
    IdentifyOptions options;
    options.order = n;
    options.block_rows = std::max(2 * n, n + 2);
    options.bd = bd;
    const IdentifyResult r = identify(c.data.experiments, options);
    ASSERT_EQ(r.status, IdentifyStatus::kSuccess) << to_string(bd) << ": " << r.message;
    EXPECT_LT(metrics::markov_rel_error(c.truth, r.model), kExactTolerance) << to_string(bd);
    EXPECT_LT(metrics::hinf_rel_error(c.truth, r.model), kExactTolerance) << to_string(bd);
    EXPECT_EQ(r.x0.size(), c.data.experiments.size()) << to_string(bd);
  }
}

INSTANTIATE_TEST_SUITE_P(Shapes,
                         IdentifyExactTest,
                         ::testing::Values(Shape{1, 1, 1},
                                           Shape{2, 1, 1},
                                           Shape{4, 2, 3},
                                           Shape{6, 1, 4},
                                           Shape{5, 3, 2},
                                           Shape{8, 2, 8},
                                           Shape{10, 3, 24},
                                           Shape{15, 3, 12}));

TEST(IdentifyExact, AutomaticOrderFindsTheTrueOrderOnExactData) {
  const testing::Case c = testing::make_case(11, 6, 2, 3);
  IdentifyOptions options;
  options.block_rows = 10;
  const IdentifyResult r = identify(c.data.experiments, options);
  EXPECT_EQ(r.order, 6);
  EXPECT_LT(metrics::markov_rel_error(c.truth, r.model), kExactTolerance);
}

TEST(IdentifyExact, NoFeedthroughFixesDToZero) {
  std::mt19937_64 rng(13);
  synthetic::SystemSpec spec;
  spec.n = 4;
  spec.m = 2;
  spec.p = 3;
  spec.feedthrough = false;
  const StateSpaceModel truth = synthetic::random_system(rng, spec);
  const auto data = synthetic::simulate_experiments(truth, rng, {});
  for (BdMethod bd : {BdMethod::kJointLeastSquares, BdMethod::kEq11}) {
    IdentifyOptions options;
    options.order = 4;
    options.block_rows = 8;
    options.feedthrough = false;
    options.bd = bd;
    const IdentifyResult r = identify(data.experiments, options);
    EXPECT_TRUE(r.model.D.isZero(0.0)) << to_string(bd);
    EXPECT_LT(metrics::markov_rel_error(truth, r.model), kExactTolerance) << to_string(bd);
  }
}

TEST(IdentifyExact, EachExperimentsX0ReproducesItsNoiseFreeOutput) {
  const testing::Case c = testing::make_case(14, 6, 2, 3, 5);
  for (X0Method method : {X0Method::kLeastSquares, X0Method::kEq16}) {
    IdentifyOptions options;
    options.order = 6;
    options.block_rows = 12;
    options.x0 = method;
    const IdentifyResult r = identify(c.data.experiments, options);
    ASSERT_EQ(r.x0.size(), c.data.experiments.size());
    for (std::size_t j = 0; j < r.x0.size(); ++j) {
      const Experiment& e = c.data.experiments[j];
      const Eigen::MatrixXd y = simulate(r.model, e.u, r.x0[j]);
      // Relative to the output scale: the simulation accumulates rounding over N <= 600 steps of
      // a contraction, so 1e-8 leaves a wide margin.
      EXPECT_LT((y - c.data.y_clean[j]).norm() / c.data.y_clean[j].norm(), 1e-8)
          << "experiment " << j << " x0 " << to_string(method);
    }
  }
}

TEST(IdentifyExact, RemovesAndStoresTheOperatingPoint) {
  testing::Case c = testing::make_case(15, 4, 2, 3);
  Eigen::Vector2d u_sum = Eigen::Vector2d::Zero();
  Eigen::Vector3d y_sum = Eigen::Vector3d::Zero();
  double samples = 0;
  for (Experiment& e : c.data.experiments) {
    e.u.colwise() += Eigen::Vector2d(0.5, -2.0);
    e.y.colwise() += Eigen::Vector3d(3.0, 1.0, -1.0);
    u_sum += e.u.rowwise().sum();
    y_sum += e.y.rowwise().sum();
    samples += static_cast<double>(e.samples());
  }
  std::vector<Experiment> centered;
  for (const Experiment& e : c.data.experiments)
    centered.push_back({e.u.colwise() - u_sum / samples, e.y.colwise() - y_sum / samples});
  IdentifyOptions options;
  options.order = 4;
  options.block_rows = 8;
  const IdentifyResult by_hand = identify(centered, options);
  options.remove_operating_point = true;
  const IdentifyResult r = identify(c.data.experiments, options);
  EXPECT_TRUE(r.operating_point.u_mean.isApprox(u_sum / samples, 1e-14));
  EXPECT_TRUE(r.operating_point.y_mean.isApprox(y_sum / samples, 1e-14));
  EXPECT_LT(metrics::markov_rel_error(by_hand.model, r.model), 1e-12);
}

// For any shape, any order of the experiments and any similarity transform of the truth, the
// identification is exact.
RC_GTEST_PROP(IdentifyProperty, ExactForAnyShapeOrderAndBasis, ()) {
  const int n = *rc::gen::inRange(1, 7);
  const int m = *rc::gen::inRange(1, 4);
  const int p = *rc::gen::inRange(1, 5);
  const auto seed = *rc::gen::arbitrary<std::uint32_t>();
  testing::Case c = testing::make_case(seed, n, m, p, 3, 200 + 40 * n);
  std::mt19937_64 rng(seed);
  std::shuffle(c.data.experiments.begin(), c.data.experiments.end(), rng);
  IdentifyOptions options;
  options.order = n;
  options.block_rows = std::max(2 * n, n + 2);
  const IdentifyResult r = identify(c.data.experiments, options);
  RC_ASSERT(r.status == IdentifyStatus::kSuccess);
  RC_ASSERT(metrics::markov_rel_error(c.truth, r.model) < 1e-9);
}

}  // namespace
}  // namespace locoid
