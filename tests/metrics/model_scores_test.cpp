#include "metrics/model_scores.hpp"

#include <gtest/gtest.h>
#include <rapidcheck/gtest.h>

#include <Eigen/LU>
#include <cmath>
#include <cstdint>
#include <limits>
#include <numbers>
#include <random>
#include <span>
#include <stdexcept>

#include "synthetic/detail/random.hpp"
#include "synthetic/random_system.hpp"

namespace locoid::metrics {
namespace {

constexpr double kTol = 1e-12;
constexpr double kInf = std::numeric_limits<double>::infinity();
// No data (a braced {} would also fit score_model's SampleSource overload).
const std::span<const Experiment> kNoExperiments;

StateSpaceModel scalar(double a, double b, double c, double d) {
  StateSpaceModel model;
  model.A = Eigen::MatrixXd::Constant(1, 1, a);
  model.B = Eigen::MatrixXd::Constant(1, 1, b);
  model.C = Eigen::MatrixXd::Constant(1, 1, c);
  model.D = Eigen::MatrixXd::Constant(1, 1, d);
  return model;
}

StateSpaceModel diagonal(std::initializer_list<double> poles, Eigen::Index m, Eigen::Index p) {
  const auto n = static_cast<Eigen::Index>(poles.size());
  StateSpaceModel model;
  model.A = Eigen::MatrixXd::Zero(n, n);
  Eigen::Index i = 0;
  for (double pole : poles) model.A(i, i) = pole, ++i;
  model.B = Eigen::MatrixXd::Ones(n, m);
  model.C = Eigen::MatrixXd::Ones(p, n);
  model.D = Eigen::MatrixXd::Zero(p, m);
  return model;
}

/// (T A T^-1, T B, C T^-1, D): the same system in another basis.
StateSpaceModel transformed(const StateSpaceModel& model, const Eigen::MatrixXd& T) {
  const Eigen::MatrixXd T_inv = T.inverse();
  return {T * model.A * T_inv, T * model.B, model.C * T_inv, model.D};
}

TEST(MarkovRelError, ScalarClosedForm) {
  // H = [d, cb, cb a, cb a^2, ...]; only d differs, so the error is |delta d| / ||H||.
  const double a = 0.8, b = 2, c = 0.5, d = 1;
  const Eigen::Index count = 50;
  const double tail = (c * b) * (c * b) * (1 - std::pow(a, 2.0 * (count - 1))) / (1 - a * a);
  const double expected = 0.25 / std::sqrt(d * d + tail);
  EXPECT_NEAR(
      markov_rel_error(scalar(a, b, c, d), scalar(a, b, c, d + 0.25), count), expected, kTol);
  EXPECT_NEAR(markov_rel_error(scalar(a, b, c, d), scalar(a, b, c, d + 0.25), 1), 0.25, kTol);
  EXPECT_EQ(markov_rel_error(scalar(a, b, c, d), scalar(a, b, c, d)), 0.0);
}

TEST(HinfRelError, ScalarIsAnalytic) {
  // G = 1 / (z - 0.5): peak 2 at w = 0. A 10% gain error gives exactly 0.1.
  EXPECT_NEAR(hinf_rel_error(scalar(0.5, 1, 1, 0), scalar(0.5, 1.1, 1, 0)), 0.1, kTol);
  // 1 / (z - 0.5) - 1 / (z + 0.5) = 1 / (z^2 - 0.25): peak 4/3 at w = 0 and pi; ratio 2/3.
  EXPECT_NEAR(hinf_rel_error(scalar(0.5, 1, 1, 0), scalar(-0.5, 1, 1, 0)), 2.0 / 3.0, kTol);
  // G = 1 / (z + 0.5) peaks at w = pi (the grid includes it): 2.
  EXPECT_NEAR(hinf_rel_error(scalar(-0.5, 1, 1, 0), scalar(-0.5, 0.5, 1, 0)), 0.5, kTol);
}

TEST(HinfRelError, MimoPeakIsTheLargestSingularValue) {
  // A static MIMO gain: G = D for every w, so the score is sigma_max(dD) / sigma_max(D).
  StateSpaceModel truth, estimate;
  truth.A = estimate.A = Eigen::MatrixXd(0, 0);
  truth.B = estimate.B = Eigen::MatrixXd(0, 2);
  truth.C = estimate.C = Eigen::MatrixXd(2, 0);
  truth.D = Eigen::Matrix2d{{3, 0}, {0, 1}};
  estimate.D = Eigen::Matrix2d{{3, 0}, {0, 2}};
  EXPECT_NEAR(hinf_rel_error(truth, estimate), 1.0 / 3.0, kTol);
}

TEST(RelativeErrors, ZeroTruth) {
  // B = 0 and D = 0: the input-output map of the truth is zero.
  const StateSpaceModel zero = scalar(0.5, 0, 1, 0);
  EXPECT_EQ(hinf_rel_error(zero, zero), 0.0);
  EXPECT_EQ(markov_rel_error(zero, zero), 0.0);
  EXPECT_EQ(hinf_rel_error(zero, scalar(0.5, 1, 1, 0)), kInf);
  EXPECT_EQ(markov_rel_error(zero, scalar(0.5, 1, 1, 0)), kInf);
}

TEST(RelativeErrors, EstimateOfOrderZero) {
  StateSpaceModel static_gain;
  static_gain.A = Eigen::MatrixXd(0, 0);
  static_gain.B = Eigen::MatrixXd(0, 1);
  static_gain.C = Eigen::MatrixXd(1, 0);
  static_gain.D = Eigen::MatrixXd::Constant(1, 1, 1.0);
  const StateSpaceModel truth = scalar(0.5, 1, 1, 1);
  // H_true = [1, 1, 0.5, 0.25, ...], H_est = [1, 0, 0, ...]: the tail is the error.
  const Eigen::MatrixXd H = markov_parameters(truth, 50);
  EXPECT_NEAR(markov_rel_error(truth, static_gain), H.bottomRows(49).norm() / H.norm(), kTol);
  // G_true - G_est = 1 / (z - 0.5), peak 2; G_true peaks at 1 + 2 = 3.
  EXPECT_NEAR(hinf_rel_error(truth, static_gain), 2.0 / 3.0, kTol);
  EXPECT_EQ(eig_match_error(truth, static_gain), kInf);
  EXPECT_EQ(eig_match_error(static_gain, static_gain), 0.0);
  EXPECT_EQ(max_principal_angle_deg(truth, static_gain, 3), 90.0);
  EXPECT_EQ(max_principal_angle_deg(static_gain, static_gain, 3), 0.0);
}

TEST(HinfRelError, PolesOnTheGrid) {
  // Integrator z = 1 sits on the grid point w = 0.
  EXPECT_THROW(hinf_rel_error(scalar(1, 1, 1, 0), scalar(0.5, 1, 1, 0)), std::invalid_argument);
  EXPECT_EQ(hinf_rel_error(scalar(0.5, 1, 1, 0), scalar(1, 1, 1, 0)), kInf);
}

TEST(EigMatchError, OptimalMatching) {
  EXPECT_NEAR(eig_match_error(diagonal({0.1, 0.5, 0.9}, 1, 1), diagonal({0.88, 0.12, 0.49}, 1, 1)),
              0.02,
              kTol);
  // Orders differ: the single estimated pole is matched to its nearest true pole.
  EXPECT_NEAR(eig_match_error(diagonal({0.1, 0.5, 0.9}, 1, 1), diagonal({0.52}, 1, 1)), 0.02, kTol);
  // Complex pair 0.6 +- 0.3j against 0.6 +- 0.31j.
  StateSpaceModel pair = diagonal({0, 0}, 1, 1), other = diagonal({0, 0}, 1, 1);
  pair.A = Eigen::Matrix2d{{0.6, 0.3}, {-0.3, 0.6}};
  other.A = Eigen::Matrix2d{{0.6, 0.31}, {-0.31, 0.6}};
  EXPECT_NEAR(eig_match_error(pair, other), 0.01, kTol);
}

TEST(EigMatchError, OrderFortyIsFine) {
  std::mt19937_64 rng(1);
  synthetic::SystemSpec spec;
  spec.n = 40;
  const StateSpaceModel truth = synthetic::random_system(rng, spec);
  StateSpaceModel shifted = truth;
  shifted.A *= 0.999;  // every pole scaled: error is 0.001 |lambda|, largest at the radius 0.95
  EXPECT_NEAR(eig_match_error(truth, shifted), 0.001 * 0.95, 1e-9);
}

TEST(PrincipalAngle, KnownAngles) {
  // n = 1, p = 2, s = 1: the subspaces are the lines through C^T.
  for (double deg : {1e-7, 1e-3, 30.0, 89.9, 90.0}) {
    const double rad = deg * std::numbers::pi / 180;
    StateSpaceModel truth = diagonal({0.5}, 1, 2), estimate = truth;
    truth.C << 1, 0;
    estimate.C << std::cos(rad), std::sin(rad);
    const double got = max_principal_angle_deg(truth, estimate, 1);
    EXPECT_NEAR(got, deg, 1e-12 * std::max(1.0, deg)) << deg;  // asin form: relative accuracy
  }
}

TEST(PrincipalAngle, SubspaceOfALargerOne) {
  // Estimate of order 2 whose observability subspace contains the true order-1 one.
  StateSpaceModel truth = diagonal({0.5}, 1, 1);
  StateSpaceModel estimate = diagonal({0.5, -0.3}, 1, 1);
  EXPECT_NEAR(max_principal_angle_deg(truth, estimate, 4), 0.0, 1e-6);
  EXPECT_GT(max_principal_angle_deg(diagonal({0.4}, 1, 1), estimate, 4), 0.1);
}

TEST(ModelScores, MismatchedShapesThrow) {
  const StateSpaceModel truth = diagonal({0.5, 0.2}, 2, 3);
  const StateSpaceModel wrong_m = diagonal({0.5, 0.2}, 1, 3);
  const StateSpaceModel wrong_p = diagonal({0.5, 0.2}, 2, 2);
  for (const StateSpaceModel* other : {&wrong_m, &wrong_p}) {
    EXPECT_THROW(markov_rel_error(truth, *other), std::invalid_argument);
    EXPECT_THROW(hinf_rel_error(truth, *other), std::invalid_argument);
    EXPECT_THROW(eig_match_error(truth, *other), std::invalid_argument);
    EXPECT_THROW(max_principal_angle_deg(truth, *other, 3), std::invalid_argument);
    EXPECT_THROW(score_model(truth, *other, kNoExperiments, {}), std::invalid_argument);
  }
  try {
    markov_rel_error(truth, wrong_m);
  } catch (const std::invalid_argument& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("expected"), std::string::npos) << what;
    EXPECT_NE(what.find("got"), std::string::npos) << what;
    EXPECT_NE(what.find("hint"), std::string::npos) << what;
  }
  StateSpaceModel broken = truth;
  broken.C.resize(3, 1);
  EXPECT_THROW(eig_match_error(truth, broken), std::invalid_argument);
  EXPECT_THROW(markov_rel_error(truth, truth, 0), std::invalid_argument);
  EXPECT_THROW(hinf_rel_error(truth, truth, 1), std::invalid_argument);
  EXPECT_THROW(max_principal_angle_deg(truth, truth, 0), std::invalid_argument);
}

TEST(ModelScores, OutputOnlyLeavesTheInputOutputScoresEmpty) {
  std::mt19937_64 rng(2);
  const synthetic::SyntheticData data =
      synthetic::sinusoid_experiments(rng, {0.2, 0.9}, {1.0, 0.99}, 2, synthetic::ExperimentSpec{});
  const ModelScores scores = score_model(data.truth, data.truth, data.experiments, data.x0);
  EXPECT_FALSE(scores.markov_rel_error);
  EXPECT_FALSE(scores.hinf_rel_error);
  ASSERT_TRUE(scores.eig_match_error);
  EXPECT_NEAR(*scores.eig_match_error, 0.0, kTol);
  ASSERT_TRUE(scores.max_principal_angle_deg);
  EXPECT_NEAR(*scores.max_principal_angle_deg, 0.0, 1e-6);
  EXPECT_NEAR(scores.spectral_radius, 1.0, kTol);
  EXPECT_NEAR(scores.fit.fit_percent_min, 100.0, 1e-9);
  EXPECT_THROW(markov_rel_error(data.truth, data.truth), std::invalid_argument);
  EXPECT_THROW(hinf_rel_error(data.truth, data.truth), std::invalid_argument);
}

TEST(ModelScores, WithoutTruthOrData) {
  const StateSpaceModel model = diagonal({0.5, -0.7}, 1, 1);
  const ModelScores scores = score_model(std::nullopt, model, kNoExperiments, {});
  EXPECT_FALSE(scores.markov_rel_error);
  EXPECT_FALSE(scores.eig_match_error);
  EXPECT_NEAR(scores.spectral_radius, 0.7, kTol);
  EXPECT_EQ(scores.fit.fit_percent.size(), 0);
}

// Similarity invariance. Every score compares invariants, so a change of basis T changes them
// only by rounding, and rounding grows with the conditioning: C T^-1 (T A T^-1)^k T B, the LU solve
// of z I - T A T^-1 and the eigenvalues of T A T^-1 all carry errors ~ cond(T)^2 eps (measured over
// 300 random cases with n <= 8 and a truth of basis condition 10: Markov 1.5e-14, 7.4e-13, 5.2e-11;
// H-inf 4.8e-14, 2.0e-12, 1.8e-10; eigenvalues 5.0e-15, 2.3e-13, 1.5e-11 at cond(T) = 1, 10, 100).
// The bounds are 1e-12 (1 + cond(T)^2), a factor >= 20 above the worst seen. The principal angle
// has a floor of ~1e-9 degrees from the ill-conditioned observability matrix itself (3.8e-8 at
// cond(T) = 100), bounded by 1e-7 (1 + cond(T)) degrees.
RC_GTEST_PROP(ModelScoresProperty, SimilarityInvariant, ()) {
  synthetic::SystemSpec spec;
  spec.n = *rc::gen::inRange<Eigen::Index>(1, 9);
  spec.m = *rc::gen::inRange<Eigen::Index>(1, 4);
  spec.p = *rc::gen::inRange<Eigen::Index>(1, 4);
  spec.max_pole_radius = 0.9;
  const double cond = *rc::gen::element(1.0, 10.0, 100.0);
  std::mt19937_64 rng(*rc::gen::arbitrary<std::uint64_t>());
  const StateSpaceModel truth = synthetic::random_system(rng, spec);
  // T = U diag(s) V^T with cond(T) = cond exactly, as random_system builds its own basis.
  const Eigen::MatrixXd U = synthetic::detail::random_orthogonal(rng, spec.n);
  const Eigen::MatrixXd V = synthetic::detail::random_orthogonal(rng, spec.n);
  Eigen::VectorXd s(spec.n);
  for (Eigen::Index i = 0; i < spec.n; ++i)
    s(i) = spec.n == 1 ? 1.0
                       : std::pow(cond, static_cast<double>(i) / static_cast<double>(spec.n - 1));
  const Eigen::MatrixXd T = U * s.asDiagonal() * V.transpose();
  const StateSpaceModel other = transformed(truth, T);
  const double tol = 1e-12 * (1 + cond * cond);
  RC_ASSERT(markov_rel_error(truth, other) < tol);
  RC_ASSERT(hinf_rel_error(truth, other, 64) < tol);  // invariance holds point by point
  RC_ASSERT(eig_match_error(truth, other) < tol);
  RC_ASSERT(max_principal_angle_deg(truth, other, spec.n + 1) < 1e-7 * (1 + cond));
  // Fit with the transformed x0 is the same number as with the original.
  synthetic::ExperimentSpec experiment_spec;
  experiment_spec.experiments = 2;
  experiment_spec.samples_min = experiment_spec.samples_max = 100;
  experiment_spec.snr_db = 20;
  const synthetic::SyntheticData data =
      synthetic::simulate_experiments(truth, rng, experiment_spec);
  std::vector<Eigen::VectorXd> x0_other;
  for (const auto& x0 : data.x0) x0_other.push_back(T * x0);
  const FitScores a = simulation_fit(truth, data.experiments, data.x0);
  const FitScores b = simulation_fit(other, data.experiments, x0_other);
  RC_ASSERT((a.fit_percent - b.fit_percent).cwiseAbs().maxCoeff() < 1e-8);
  RC_ASSERT((a.vaf_percent - b.vaf_percent).cwiseAbs().maxCoeff() < 1e-8);
}

}  // namespace
}  // namespace locoid::metrics
