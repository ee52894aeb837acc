// The warm-up pasts (warmup_past.hpp): a walk that repeats itself under a rigid motion gets its
// true past back, a capture that starts at rest stands, a short one is reflected.
#include "reference/locomotion/warmup_past.hpp"

#include <gtest/gtest.h>
#include <rapidcheck/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <numbers>

#include "reference/locomotion/gait_signals.hpp"

namespace locoid {
namespace {

constexpr double kFrameTime = 1.0 / 30;
// Positions are metres of order 10 built from sines and cosines: 1e-9 m is rounding.
constexpr double kPastTol = 1e-9;

// A walk along a circle of radius `radius` (straight when radius is 0) at `speed`, turning
// left, with a bob and a sway of period `period` frames: frame t is frame t - period moved by
// one rigid motion, for every t, so its past is known in closed form.
struct RepeatingWalk {
  double radius, speed, bob, sway, phase;
  Eigen::Index period;

  double heading(double t) const { return radius > 0 ? speed * t * kFrameTime / radius : 0.3; }
  Eigen::Vector3d at(double t) const {
    const double s = speed * t * kFrameTime, th = heading(t);
    const double cycle = 2 * std::numbers::pi * t / static_cast<double>(period) + phase;
    // Along the path: forward (sin th, 0, cos th), left (cos th, 0, -sin th) at yaw th.
    Eigen::Vector3d p = radius > 0
                            ? Eigen::Vector3d(radius * (1 - std::cos(th)), 0, radius * std::sin(th))
                            : Eigen::Vector3d(s * std::sin(th), 0, s * std::cos(th));
    p += sway * std::sin(cycle) * Eigen::Vector3d(std::cos(th), 0, -std::sin(th));
    p(1) = 0.95 + bob * std::cos(2 * cycle);
    return p;
  }
  Eigen::Matrix3Xd positions(Eigen::Index first, Eigen::Index count) const {
    Eigen::Matrix3Xd X(3, count);
    for (Eigen::Index j = 0; j < count; ++j) X.col(j) = at(static_cast<double>(first + j));
    return X;
  }
  Eigen::VectorXd headings(Eigen::Index first, Eigen::Index count) const {
    Eigen::VectorXd h(count);
    for (Eigen::Index j = 0; j < count; ++j) h(j) = heading(static_cast<double>(first + j));
    return h;
  }
};

RC_GTEST_PROP(WarmupPastProperty, ARepeatingWalkGetsItsTruePastBack, ()) {
  const Eigen::Index stride = *rc::gen::inRange(20, 41);
  const RepeatingWalk walk{
      *rc::gen::element(0.0, 1.0, 2.0, 15.0),
      *rc::gen::inRange(70, 181) * 1e-2,
      *rc::gen::inRange(5, 40) * 1e-3,
      *rc::gen::inRange(10, 50) * 1e-3,  // a sway at the stride: without, it repeats every step
      *rc::gen::inRange(0, 628) * 1e-2,
      *rc::gen::inRange<Eigen::Index>(std::lround(0.75 * stride), std::lround(1.35 * stride) + 1)};
  const Eigen::Index N = 3 * walk.period, k = 2 * stride;
  const Eigen::Matrix3Xd X = walk.positions(0, N);
  const Eigen::VectorXd theta = walk.headings(0, N);
  RC_ASSERT(repeating_lag(X, theta, kFrameTime, stride, WarmupTuning{}) == walk.period);
  const PelvisTrajectory e = captured_past(X, theta, k, kFrameTime, stride, WarmupTuning{});
  RC_ASSERT(e.position.cols() == N + k);
  RC_ASSERT((e.position - walk.positions(-k, N + k)).cwiseAbs().maxCoeff() < kPastTol);
  RC_ASSERT((e.heading_rad - walk.headings(-k, N + k)).cwiseAbs().maxCoeff() < kPastTol);
}

TEST(WarmupPast, ACaptureThatStartsAtRestStandsBeforeIt) {
  const Eigen::Index N = 90, k = 40, still = 10;
  const RepeatingWalk walk{0, 1.1, 0.02, 0.03, 0, 33};
  Eigen::Matrix3Xd X(3, N);
  X.leftCols(still).colwise() = walk.at(0);
  X.rightCols(N - still) = walk.positions(0, N - still);
  const Eigen::VectorXd theta = walk.headings(0, N);
  const PelvisTrajectory e = captured_past(X, theta, k, kFrameTime, 33, WarmupTuning{});
  for (Eigen::Index j = 0; j < k; ++j) {
    EXPECT_EQ(e.position.col(j), X.col(0)) << "past frame " << j;
    EXPECT_EQ(e.heading_rad(j), theta(0));
  }
  EXPECT_EQ(e.position.rightCols(N), X);
}

TEST(WarmupPast, AWalkTooShortForTwoLagsIsReflected) {
  const RepeatingWalk walk{2.0, 1.1, 0.02, 0.03, 0.5, 33};
  const Eigen::Index N = 40, stride = 33;  // shorter than two lags of 0.7 strides (2 x 23)
  const Eigen::Matrix3Xd X = walk.positions(0, N);
  const Eigen::VectorXd theta = walk.headings(0, N);
  EXPECT_EQ(repeating_lag(X, theta, kFrameTime, stride, WarmupTuning{}), 0);
  const PelvisTrajectory e = captured_past(X, theta, 20, kFrameTime, stride, WarmupTuning{});
  const PelvisTrajectory r = reflected_past(X, theta, 20);
  EXPECT_EQ(e.position, r.position);
  EXPECT_EQ(e.heading_rad, r.heading_rad);
}

TEST(WarmupPast, ReflectionIsOddHorizontallyAndEvenInHeightAndHeading) {
  const RepeatingWalk walk{2.0, 1.1, 0.02, 0.03, 0.5, 33};
  const Eigen::Matrix3Xd X = walk.positions(0, 30);
  const Eigen::VectorXd theta = walk.headings(0, 30);
  const Eigen::Index k = 12;
  const PelvisTrajectory e = reflected_past(X, theta, k);
  for (Eigen::Index j = 1; j <= k; ++j) {
    EXPECT_NEAR(e.position(0, k - j), 2 * X(0, 0) - X(0, j), kPastTol);
    EXPECT_NEAR(e.position(2, k - j), 2 * X(2, 0) - X(2, j), kPastTol);
    EXPECT_EQ(e.position(1, k - j), X(1, j));
    EXPECT_EQ(e.heading_rad(k - j), theta(j));
  }
}

}  // namespace
}  // namespace locoid
