// The zig-zags of an artificial path (reference/locomotion/zigzag.hpp) and the path walked at a
// speed (path_walk.hpp).
#include "reference/locomotion/zigzag.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <stdexcept>

#include "reference/locomotion/gait_signals.hpp"
#include "reference/locomotion/learn.hpp"
#include "reference/locomotion/path_walk.hpp"
#include "tests/reference/locomotion/procedural_captures.hpp"
#include "tests/reference/locomotion/tiny_model.hpp"

namespace locoid {
namespace {

TEST(PathWalk, StepsOfTheSpeedStopWithinOneStepOfTheEnd) {
  Path line;
  line.segments = {LineSegment{10.0}};
  const double step = 1.3 / 30.0;
  const PelvisTrajectory p = sample_path_walk(line, 1.3, 1.0 / 30.0, 0.95);
  // K = floor(10 / step) = 230 steps of exactly the speed, the last 3.3 cm before the end.
  ASSERT_EQ(p.frames(), 231);
  for (Eigen::Index t = 1; t < p.frames(); ++t)
    EXPECT_NEAR((p.position.col(t) - p.position.col(t - 1)).norm(), step, 1e-12);
  EXPECT_NEAR(p.position(0, 230), 230 * step, 1e-12);
  EXPECT_LT(10.0 - p.position(0, 230), step);
  // The first frames do not depend on the path's length.
  Path longer;
  longer.segments = {LineSegment{10.0}, ArcSegment{2.0, 1.0}};
  const PelvisTrajectory q = sample_path_walk(longer, 1.3, 1.0 / 30.0, 0.95);
  EXPECT_EQ(q.position.leftCols(231), p.position);
  EXPECT_THROW(sample_path_walk(line, 0, 1.0 / 30.0, 0.95), std::invalid_argument);
  EXPECT_THROW(sample_path_walk(Path{}, 1.3, 1.0 / 30.0, 0.95), std::invalid_argument);
}

TEST(Zigzag, AddedInTheHeadingFrame) {
  // Walking along +X (theta = pi / 2) the character's left, heading x, is world -Z.
  const Eigen::Index N = 5;
  const PelvisTrajectory smooth{test::straight_path(N, std::numbers::pi / 2, 1.0, 0.9),
                                Eigen::VectorXd::Constant(N, std::numbers::pi / 2)};
  Eigen::Matrix3Xd zigzag = Eigen::Matrix3Xd::Zero(3, N);
  zigzag.row(0).setConstant(0.03);
  zigzag.row(1).setConstant(0.01);
  const PelvisTrajectory X = add_zigzag(smooth, zigzag);
  EXPECT_EQ(X.heading_rad, smooth.heading_rad);
  for (Eigen::Index t = 0; t < N; ++t) {
    EXPECT_NEAR(X.position(0, t), smooth.position(0, t), 1e-12);
    EXPECT_NEAR(X.position(1, t), 0.91, 1e-12);
    EXPECT_NEAR(X.position(2, t), -0.03, 1e-12);
  }
}

TEST(Zigzag, FreeResponseIsEquationTwenty) {
  // The tiny model's oscillator rotates (x1, x2) by kTinyZigzagRad a frame; X_tilde = (x1, 0.02,
  // 0).
  const LocomotionModel m = test::tiny_model();
  const Eigen::Matrix3Xd z = free_zigzag(m, Eigen::Vector2d(0.04, 0), 12);
  for (Eigen::Index t = 0; t < 12; ++t) {
    EXPECT_NEAR(z(0, t), 0.04 * std::cos(test::kTinyZigzagRad * static_cast<double>(t)), 1e-12);
    EXPECT_NEAR(z(1, t), 0.02, 1e-12);
  }
}

TEST(Zigzag, SustainedKeepsItsAmplitudeAndStepsFasterWhenFaster) {
  const LocomotionModel m = learn_locomotion(test::procedural_captures(6, 5), {});
  const TrialZigzag fit = fit_trial_zigzag(m, 0, m.tuning.oscillator);
  EXPECT_GE(fit.frequency_ratio, m.tuning.oscillator.trial_ratio_min);
  EXPECT_LE(fit.frequency_ratio, m.tuning.oscillator.trial_ratio_max);
  const Eigen::Index N = 1800;  // 60 s
  const Eigen::Matrix3Xd slow = synthesize_zigzag(m, 0.8, N, m.tuning.oscillator);
  const Eigen::Matrix3Xd fast = synthesize_zigzag(m, 1.6, N, m.tuning.oscillator);
  // The sway's range in the last 10 s against the first 10 s: sustained, within 10 %.
  const auto range = [](const Eigen::Matrix3Xd& z, Eigen::Index from) {
    return z.row(0).segment(from, 300).maxCoeff() - z.row(0).segment(from, 300).minCoeff();
  };
  EXPECT_NEAR(range(slow, N - 300) / range(slow, 0), 1, 0.1);
  // Cadence: zero crossings of the centred sway, (1.6 / 0.8)^0.58 = 1.49 times as many.
  const auto crossings = [](const Eigen::Matrix3Xd& z) {
    const Eigen::RowVectorXd s = z.row(0).array() - z.row(0).mean();
    int n = 0;
    for (Eigen::Index t = 1; t < s.size(); ++t) n += (s(t - 1) < 0) != (s(t) < 0);
    return static_cast<double>(n);
  };
  EXPECT_NEAR(crossings(fast) / crossings(slow), std::pow(2.0, 0.58), 0.1);
}

}  // namespace
}  // namespace locoid
