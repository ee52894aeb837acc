#include "reference/rotation/rotation.hpp"

#include <gtest/gtest.h>
#include <rapidcheck/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include "tests/reference/rotation/generators.hpp"

namespace locoid {
namespace {

constexpr double kEps = std::numeric_limits<double>::epsilon();
constexpr double kTol = 16 * kEps;

// Slow but obviously correct oracle: long double, no branches.
Eigen::Vector4d exp_oracle_wxyz(const Eigen::Vector3d& v) {
  const long double t = std::sqrt((long double)v.squaredNorm());
  if (t == 0) return {1, 0, 0, 0};
  const long double k = std::sin(t / 2) / t;
  return {double(std::cos(t / 2)), double(k * v.x()), double(k * v.y()), double(k * v.z())};
}

double quat_distance_up_to_sign(const Eigen::Quaterniond& a, const Eigen::Quaterniond& b) {
  return std::min((a.coeffs() - b.coeffs()).norm(), (a.coeffs() + b.coeffs()).norm());
}

TEST(ExpMap, IdentityIsExact) {
  const Eigen::Quaterniond q = exp_map(Eigen::Vector3d::Zero().eval());
  EXPECT_EQ(q.w(), 1.0);
  EXPECT_EQ(q.vec().norm(), 0.0);
  EXPECT_EQ(log_map(Eigen::Quaterniond::Identity()), Eigen::Vector3d::Zero());
}

TEST(ExpMap, At1eMinus8MatchesOracleAndRoundTrips) {
  const Eigen::Vector3d v = 1e-8 * Eigen::Vector3d(0.6, -0.8, 0.0);
  const Eigen::Quaterniond q = exp_map(v);
  EXPECT_LT((to_wxyz(q) - exp_oracle_wxyz(v)).norm(), kTol * 1e-8 + 1e-30);
  EXPECT_LT((log_map(q) - v).norm(), kTol * 1e-8) << log_map(q).transpose();
}

TEST(ExpMap, BothSidesOfTheTaylorSwitch) {
  const double switch_angle = detail::kTaylorAngle<double>;
  for (double theta : {switch_angle * (1 - 1e-9),
                       switch_angle,
                       switch_angle * (1 + 1e-9),
                       0.5 * switch_angle,
                       2 * switch_angle}) {
    const Eigen::Vector3d v = theta * Eigen::Vector3d(1, 2, 2) / 3.0;
    const Eigen::Quaterniond q = exp_map(v);
    EXPECT_LT((to_wxyz(q) - exp_oracle_wxyz(v)).norm(), 4 * kEps) << "theta " << theta;
    EXPECT_NEAR(q.norm(), 1.0, 2 * kEps);
    EXPECT_LT((log_map(q) - v).norm(), 4 * kEps * theta) << "theta " << theta;
  }
}

TEST(LogMap, BothSidesOfItsTaylorSwitch) {
  // log switches on s = |q_vec| < kTaylorAngle / 2.
  const double s_switch = detail::kTaylorAngle<double> / 2;
  for (double s : {s_switch * (1 - 1e-12), s_switch * (1 + 1e-12)}) {
    const double theta = 2 * std::asin(s);
    const Eigen::Quaterniond q(std::sqrt(1 - s * s), 0, s, 0);
    EXPECT_NEAR(log_map(q).y(), theta, 4 * kEps * theta);
  }
}

TEST(ExpMap, NearPiIsExact) {
  const double theta = std::numbers::pi - 1e-8;
  const Eigen::Vector3d axis = Eigen::Vector3d(2, -3, 6) / 7.0;
  const Eigen::Quaterniond q = exp_map((theta * axis).eval());
  EXPECT_LT((to_wxyz(q) - exp_oracle_wxyz(theta * axis)).norm(), 4 * kEps);
  const Eigen::Vector3d back = log_map(q);
  // acos(w) would lose ~8 digits here; atan2 keeps full precision.
  EXPECT_NEAR(back.norm(), theta, 8 * kEps);
  EXPECT_LT((back - theta * axis).norm(), 8 * kEps);
}

TEST(ExpMap, AtPiChoosesAConsistentSign) {
  const Eigen::Vector3d axis = Eigen::Vector3d(-2, 3, 6) / 7.0;
  const Eigen::Vector3d a = log_map(exp_map((std::numbers::pi * axis).eval()));
  const Eigen::Vector3d b = log_map(exp_map((-std::numbers::pi * axis).eval()));
  EXPECT_NEAR(a.norm(), std::numbers::pi, 8 * kEps);
  // +pi axis and -pi axis are the same rotation; both logs pick the same representative, the one
  // whose first non-zero component is positive.
  EXPECT_LT((a - b).norm(), 1e-7);
  EXPECT_GT(a.x(), 0);
  // Exactly w = 0:
  const Eigen::Vector3d c = log_map(Eigen::Quaterniond(0, -0.6, 0.8, 0));
  EXPECT_LT((c - std::numbers::pi * Eigen::Vector3d(0.6, -0.8, 0)).norm(), 4 * kEps);
  const Eigen::Vector3d d = log_map(Eigen::Quaterniond(0, 0, 0, -1));
  EXPECT_LT((d - Eigen::Vector3d(0, 0, std::numbers::pi)).norm(), 4 * kEps);
}

TEST(ExpMap, FloatVersionIsAccurate) {
  const Eigen::Vector3f v(0.3f, -0.2f, 0.1f);
  const Eigen::Vector3f back = log_map(exp_map(v));
  EXPECT_LT((back - v).norm(), 1e-6f);
  const Eigen::Vector3f tiny(1e-8f, 0, 0);
  EXPECT_NEAR(log_map(exp_map(tiny)).x(), 1e-8f, 1e-14f);
}

TEST(Reparameterize, MapsIntoTheBallOfRadiusPi) {
  const Eigen::Vector3d axis(0, 0, 1);
  EXPECT_LT((reparameterize_exp_map((1.5 * std::numbers::pi * axis).eval()) +
             0.5 * std::numbers::pi * axis)
                .norm(),
            1e-15);
  EXPECT_LT((reparameterize_exp_map((4.2 * std::numbers::pi * axis).eval()) -
             0.2 * std::numbers::pi * axis)
                .norm(),
            1e-14);
  EXPECT_EQ(reparameterize_exp_map(Eigen::Vector3d::Zero().eval()), Eigen::Vector3d::Zero());
}

TEST(Matrix, QuaternionMatrixRoundTripAndBadInput) {
  const Eigen::Quaterniond q = exp_map(Eigen::Vector3d(0.4, -1.2, 2.9));
  const Eigen::Quaterniond back = to_quaternion(to_matrix(q));
  EXPECT_LT(quat_distance_up_to_sign(q, back), 4 * kEps);
  EXPECT_GE(back.w(), 0);
  EXPECT_THROW(to_quaternion(2 * Eigen::Matrix3d::Identity()), std::invalid_argument);
  EXPECT_THROW(to_quaternion(-Eigen::Matrix3d::Identity()), std::invalid_argument);
}

TEST(Geodesic, KnownAnglesIncludingNearZeroAndPi) {
  const Eigen::Quaterniond a = exp_map(Eigen::Vector3d(0.1, 0.2, 0.3));
  for (double angle : {0.0, 1e-8, 0.5, std::numbers::pi - 1e-8, std::numbers::pi}) {
    const Eigen::Quaterniond b = a * exp_map((angle * Eigen::Vector3d(0, 1, 0)).eval());
    EXPECT_NEAR(geodesic_angle(a, b), angle, 8 * kEps + 4 * kEps * angle) << angle;
  }
  EXPECT_EQ(geodesic_angle(a, Eigen::Quaterniond(-a.coeffs())), 0.0);
  EXPECT_NEAR(
      geodesic_angle(to_matrix(a), Eigen::Matrix3d::Identity()), 0.2 * std::sqrt(3.5), 1e-15);
}

RC_GTEST_PROP(ExpMapProperty, ExpOfLogIsPlusOrMinusQ, ()) {
  const Eigen::Quaterniond q = test::random_quaternion();
  RC_ASSERT(quat_distance_up_to_sign(exp_map(log_map(q)), q) < 8 * kEps);
}

RC_GTEST_PROP(ExpMapProperty, LogOfExpIsVInsideTheBall, ()) {
  const Eigen::Vector3d v = test::random_exp_map(0, std::numbers::pi * (1 - 1e-9));
  RC_ASSERT((log_map(exp_map(v)) - v).norm() < 32 * kEps * std::max(1.0, v.norm()));
}

RC_GTEST_PROP(ExpMapProperty, LogOfExpNearZero, ()) {
  const Eigen::Vector3d v = test::random_exp_map(0, 1e-2);
  RC_ASSERT((log_map(exp_map(v)) - v).norm() <= 8 * kEps * v.norm());
}

// Near pi the quaternion's w = cos(theta / 2) is tiny but the angle comes from atan2 of the
// vector part and w, so log stays exact: |v| from pi - 1e-3 down to pi (1 - 1e-12).
RC_GTEST_PROP(ExpMapProperty, LogOfExpNearPi, ()) {
  const double gap = std::pow(10.0, -test::uniform(3, 12));
  const Eigen::Vector3d v = (std::numbers::pi - gap * std::numbers::pi) * test::random_axis();
  const Eigen::Vector3d back = log_map(exp_map(v));
  RC_ASSERT(back.norm() <= std::numbers::pi);
  RC_ASSERT((back - v).norm() < 32 * kEps * std::numbers::pi);
}

// Quaternions with w within 1e-9 of 0 (rotations within 2e-9 rad of pi), either sign: exp of
// log is the same rotation, and log lands in the closed ball of radius pi.
RC_GTEST_PROP(ExpMapProperty, ExpOfLogNearPi, ()) {
  const Eigen::Vector3d axis = test::random_axis();
  const double w = test::uniform(-1e-9, 1e-9);
  const double xyz = std::sqrt(1 - w * w) * (*rc::gen::arbitrary<bool>() ? 1.0 : -1.0);
  const Eigen::Quaterniond q(w, xyz * axis.x(), xyz * axis.y(), xyz * axis.z());
  const Eigen::Vector3d v = log_map(q);
  RC_ASSERT(v.norm() <= std::numbers::pi + 4 * kEps);
  RC_ASSERT(quat_distance_up_to_sign(exp_map(v), q) < 8 * kEps);
}

// The float instantiation keeps single precision on both sides of its Taylor switch (5e-2).
RC_GTEST_PROP(ExpMapProperty, FloatRoundTrip, ()) {
  const Eigen::Vector3f v = test::random_exp_map(0, 3.1).cast<float>();
  constexpr float kFloatEps = std::numeric_limits<float>::epsilon();
  RC_ASSERT((log_map(exp_map(v)) - v).norm() <= 64 * kFloatEps * std::max(1.0f, v.norm()));
}

RC_GTEST_PROP(ExpMapProperty, ReparameterizedIsTheSameRotation, ()) {
  const Eigen::Vector3d v = test::random_exp_map(0, 20);
  const Eigen::Vector3d r = reparameterize_exp_map(v);
  RC_ASSERT(r.norm() <= std::numbers::pi + 1e-12);
  RC_ASSERT(geodesic_angle(exp_map(v), exp_map(r)) < 1e-12);
}

RC_GTEST_PROP(GeodesicProperty, IsAMetric, ()) {
  const Eigen::Quaterniond a = test::random_quaternion(), b = test::random_quaternion(),
                           c = test::random_quaternion();
  const double ab = geodesic_angle(a, b), ba = geodesic_angle(b, a);
  RC_ASSERT(std::abs(ab - ba) < 4 * kEps);
  RC_ASSERT(ab >= 0.0);
  RC_ASSERT(ab <= std::numbers::pi + 4 * kEps);
  RC_ASSERT(geodesic_angle(a, a) < 4 * kEps);
  RC_ASSERT(ab <= geodesic_angle(a, c) + geodesic_angle(c, b) + 16 * kEps);
}

}  // namespace
}  // namespace locoid
