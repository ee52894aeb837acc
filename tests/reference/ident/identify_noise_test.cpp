// Behaviour of multi-dataset PO-MOESP beyond exact data: why the multi-dataset extension is
// needed, consistency under noise, invariance to initial states and order selection.
#include <gtest/gtest.h>
#include <rapidcheck/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>

#include "metrics/model_scores.hpp"
#include "metrics/slope.hpp"
#include "reference/ident/concatenate.hpp"
#include "reference/ident/identify.hpp"
#include "tests/reference/ident/test_systems.hpp"

namespace locoid {
namespace {

IdentifyOptions fixed(Eigen::Index n, Eigen::Index s) {
  IdentifyOptions options;
  options.order = n;
  options.block_rows = s;
  return options;
}

TEST(IdentifyMultiDataset, IsExactWhereConcatenationIsNot) {
  const testing::Case c = testing::make_case(21, 4, 2, 3, 5, 300);
  const IdentifyResult multi = identify(c.data.experiments, fixed(4, 8));
  const std::vector<Experiment> one{concatenate(c.data.experiments)};
  const IdentifyResult glued = identify(one, fixed(4, 8));
  const double multi_error = metrics::markov_rel_error(c.truth, multi.model);
  const double glued_error = metrics::markov_rel_error(c.truth, glued.model);
  EXPECT_LT(multi_error, 1e-10);
  // Hankel columns that straddle a boundary mix two initial states: the glued record is not the
  // output of one LTI system, and the error is of the order of the boundary transients' share.
  EXPECT_GT(glued_error, 1e-4) << "concatenation should not be exact";
}

TEST(IdentifyMultiDataset, ModelDoesNotDependOnInitialStates) {
  testing::Case c = testing::make_case(22, 5, 2, 2, 4, 300);
  std::vector<Experiment> at_rest;
  for (const Experiment& e : c.data.experiments)
    at_rest.push_back({e.u, simulate(c.truth, e.u, Eigen::VectorXd::Zero(5))});
  const IdentifyResult excited = identify(c.data.experiments, fixed(5, 10));
  const IdentifyResult resting = identify(at_rest, fixed(5, 10));
  EXPECT_LT(metrics::markov_rel_error(excited.model, resting.model), 1e-10);
  for (const Eigen::VectorXd& x0 : resting.x0) EXPECT_LT(x0.norm(), 1e-8);
}

RC_GTEST_PROP(IdentifyProperty, InvariantToTheScaleOfInitialStates, ()) {
  const auto seed = *rc::gen::arbitrary<std::uint32_t>();
  const double scale = *rc::gen::element(0.0, 0.1, 1.0, 10.0, 100.0);
  std::mt19937_64 rng(seed);
  synthetic::SystemSpec system;
  system.n = 3;
  system.m = 1;
  system.p = 2;
  const StateSpaceModel truth = synthetic::random_system(rng, system);
  synthetic::ExperimentSpec spec;
  spec.x0_scale = scale;
  spec.samples_min = 200;
  spec.samples_max = 300;
  const auto data = synthetic::simulate_experiments(truth, rng, spec);
  const IdentifyResult r = identify(data.experiments, fixed(3, 6));
  RC_ASSERT(metrics::markov_rel_error(truth, r.model) < 1e-9);
}

// At 20 dB the Markov error of a consistent estimator falls like N^{-1/2}. Averaging log errors
// over seeds tames the spread of single runs; the fitted log-log slope must lie in [-0.8, -0.3]
// (-1/2 expected; the band allows the O(1/N) bias terms at small N and seed-to-seed noise).
TEST(IdentifyConsistency, MarkovErrorFallsLikeInverseSquareRootOfN) {
  const std::vector<Eigen::Index> lengths{250, 1000, 4000, 16000};
  std::vector<double> log_n, log_error;
  for (Eigen::Index N : lengths) {
    double sum = 0;
    constexpr int kSeeds = 6;
    for (int seed = 0; seed < kSeeds; ++seed) {
      std::mt19937_64 rng(100 + seed);
      synthetic::SystemSpec system;
      system.n = 2;
      system.m = 1;
      system.p = 2;
      system.max_pole_radius = 0.8;
      const StateSpaceModel truth = synthetic::random_system(rng, system);
      synthetic::ExperimentSpec spec;
      spec.experiments = 3;
      spec.samples_min = spec.samples_max = N;
      spec.snr_db = 20;
      const auto data = synthetic::simulate_experiments(truth, rng, spec);
      const IdentifyResult r = identify(data.experiments, fixed(2, 6));
      sum += std::log(metrics::markov_rel_error(truth, r.model));
    }
    log_n.push_back(std::log(static_cast<double>(N)));
    log_error.push_back(sum / kSeeds);
  }
  const double slope = metrics::least_squares_slope(
      Eigen::Map<const Eigen::VectorXd>(log_n.data(), static_cast<Eigen::Index>(log_n.size())),
      Eigen::Map<const Eigen::VectorXd>(log_error.data(),
                                        static_cast<Eigen::Index>(log_error.size())));
  EXPECT_GT(slope, -0.8);
  EXPECT_LT(slope, -0.3);
}

// Eq. (11) and the joint least squares complete the same A, C with B, D: the joint least squares
// is the output-error optimum, eq. (11) an instrumental-variable estimate from the R factor
// (inputs as instruments). Both are consistent, so their Markov errors are of one size: measured
// ratios 0.97-1.84 over these four draws at 30 dB; 2.5 leaves a margin for other BLAS builds.
TEST(IdentifyNoise, Eq11IsCloseToJointLeastSquares) {
  double worst_ratio = 0;
  for (std::uint64_t seed : {51, 52, 53, 54}) {
    const testing::Case c = testing::make_case(seed, 4, 2, 3, 4, 1000, 30);
    IdentifyOptions options = fixed(4, 8);
    const double ls =
        metrics::markov_rel_error(c.truth, identify(c.data.experiments, options).model);
    options.bd = BdMethod::kEq11;
    const double eq11 =
        metrics::markov_rel_error(c.truth, identify(c.data.experiments, options).model);
    worst_ratio = std::max(worst_ratio, eq11 / ls);
  }
  RecordProperty("worst_markov_ratio_eq11_to_ls", std::to_string(worst_ratio));
  EXPECT_LT(worst_ratio, 2.5);
}

// n = 15, (m, p) = (3, 12) at 10, 20 and 30 dB. At high SNR every mode stands above the noise bulk;
// at 10 dB the weakest modes sink into it and no rule can see them. The noise-floor rule must stay
// within 2 of the truth at 20 and 30 dB, find at least 10 modes at 10 dB, and never choose fewer
// than SLICOT's largest-gap rule, which stops at the largest gap between strong and weak modes.
TEST(OrderSelection, NoiseFloorRuleTracksTheTrueOrderUnderNoise) {
  for (double snr : {30.0, 20.0, 10.0}) {
    const testing::Case c = testing::make_case(31, 15, 3, 12, 6, 1500, snr);
    IdentifyOptions options;
    options.block_rows = 20;
    options.bd = BdMethod::kEq11;
    const IdentifyResult floor_rule = identify(c.data.experiments, options);
    options.order_rule = OrderRule::kLargestGap;
    const IdentifyResult gap_rule = identify(c.data.experiments, options);
    const std::string why =
        std::to_string(snr) + " dB; largest gap chose " + std::to_string(gap_rule.order);
    if (snr >= 20) {
      EXPECT_NEAR(floor_rule.order, 15, 2) << why;
    }
    EXPECT_GE(floor_rule.order, 10) << why;
    EXPECT_GE(floor_rule.order, gap_rule.order) << why;
    RecordProperty(
        "order_at_" + std::to_string(static_cast<int>(snr)) + "dB",
        std::to_string(floor_rule.order) + " (largest gap " + std::to_string(gap_rule.order) + ")");
  }
}

TEST(IdentifyStatusReport, ConstantInputIsNotPersistentlyExciting) {
  testing::Case c = testing::make_case(41, 2, 1, 1);
  for (Experiment& e : c.data.experiments) {
    e.u.setOnes();
    e.y = simulate(c.truth, e.u, Eigen::VectorXd::Zero(2));
  }
  const IdentifyResult r = identify(c.data.experiments, fixed(2, 4));
  EXPECT_EQ(r.status, IdentifyStatus::kNotPersistentlyExciting);
  EXPECT_NE(r.message.find("input not persistently exciting of order 2s = 8"), std::string::npos)
      << r.message;
  EXPECT_TRUE(r.model.A.allFinite());
}

TEST(IdentifyStatusReport, CarriesSingularValuesConditionAndTimes) {
  const testing::Case c = testing::make_case(42, 3, 1, 2);
  const IdentifyResult r = identify(c.data.experiments, fixed(3, 6));
  EXPECT_EQ(r.singular_values.size(), 12);
  EXPECT_EQ(r.order, 3);
  EXPECT_EQ(r.block_rows, 6);
  EXPECT_GE(r.condition.ac, 1.0);
  EXPECT_GE(r.condition.bd, 1.0);
  EXPECT_GE(r.condition.x0, 1.0);
  EXPECT_GT(r.seconds.total, 0.0);
  EXPECT_GE(r.seconds.total, r.seconds.rfactor + r.seconds.svd);
}

}  // namespace
}  // namespace locoid
