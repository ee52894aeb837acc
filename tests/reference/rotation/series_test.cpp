#include "reference/rotation/series.hpp"

#include <gtest/gtest.h>
#include <rapidcheck/gtest.h>

#include <numbers>
#include <vector>

#include "reference/rotation/rotation.hpp"
#include "tests/reference/rotation/generators.hpp"

namespace locoid {
namespace {

TEST(SignContinuity, FlipsFramesThatPointAway) {
  std::vector<Eigen::Quaterniond> q = {
      exp_map(Eigen::Vector3d(0, 0, 3.0)),
      Eigen::Quaterniond(-exp_map(Eigen::Vector3d(0, 0, 3.1)).coeffs()),
      exp_map(Eigen::Vector3d(0, 0, 3.2))};
  make_sign_continuous(q);
  EXPECT_GT(q[0].coeffs().dot(q[1].coeffs()), 0);
  EXPECT_GT(q[1].coeffs().dot(q[2].coeffs()), 0);
}

TEST(Unwrap, RotationThroughPiHasNoJump) {
  // A rotation about z from 0 to 3 pi: log jumps from +pi to -pi; the unwrapped signal does not.
  std::vector<Eigen::Quaterniond> q;
  for (int t = 0; t <= 300; ++t)
    q.push_back(exp_map((Eigen::Vector3d(0, 0, 1) * 3 * std::numbers::pi * t / 300).eval()));
  const std::vector<Eigen::Vector3d> v = exp_map_series(q);
  for (int t = 0; t <= 300; ++t) EXPECT_NEAR(v[t].z(), 3 * std::numbers::pi * t / 300, 1e-12) << t;
}

TEST(Unwrap, IdentityAfterAFullTurnStaysOnTheShell) {
  const Eigen::Vector3d prev(0, 0, 2 * std::numbers::pi - 0.01);
  const Eigen::Vector3d u = unwrap_exp_map(Eigen::Vector3d::Zero(), prev);
  EXPECT_NEAR(u.z(), 2 * std::numbers::pi, 1e-15);
  EXPECT_EQ(unwrap_exp_map(Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()),
            Eigen::Vector3d::Zero());
}

TEST(Unwrap, PicksTheNegatedRepresentativeWhenCloser) {
  // v = v_hat * (pi - 0.1); previous near -v_hat (pi + 0.05): -v_hat (2 pi - theta) is closer.
  const Eigen::Vector3d axis(1, 0, 0);
  const Eigen::Vector3d u = unwrap_exp_map(((std::numbers::pi - 0.1) * axis).eval(),
                                           (-(std::numbers::pi + 0.05) * axis).eval());
  EXPECT_LT((u + (std::numbers::pi + 0.1) * axis).norm(), 1e-14);
}

// Sign continuity on random sequences: q[0] untouched, every frame +-q[t] exactly (the same
// rotation), and consecutive frames never point away from each other.
RC_GTEST_PROP(SignContinuityProperty, NeighboursAgreeInSignAndRotationsAreKept, ()) {
  const int frames = *rc::gen::inRange(1, 50);
  std::vector<Eigen::Quaterniond> original;
  for (int t = 0; t < frames; ++t) original.push_back(test::random_quaternion());
  std::vector<Eigen::Quaterniond> q = original;
  make_sign_continuous(q);
  RC_ASSERT(q[0].coeffs() == original[0].coeffs());
  for (int t = 0; t < frames; ++t)
    RC_ASSERT(q[t].coeffs() == original[t].coeffs() || q[t].coeffs() == -original[t].coeffs());
  for (int t = 1; t < frames; ++t) RC_ASSERT(q[t].coeffs().dot(q[t - 1].coeffs()) >= 0);
}

// A smooth random rotation path: small random steps from a random start inside the ball.
RC_GTEST_PROP(UnwrapProperty, JumpIsBoundedByTheGeodesicStep, ()) {
  const int frames = *rc::gen::inRange(2, 60);
  const double max_step = *rc::gen::element(1e-6, 1e-3, 0.02, 0.05);
  std::vector<Eigen::Quaterniond> q = {exp_map(test::random_exp_map(0, std::numbers::pi))};
  for (int t = 1; t < frames; ++t)
    q.push_back(q.back() * exp_map(test::random_exp_map(0, max_step)));
  // Random signs on top: the series must not care.
  for (auto& x : q)
    if (*rc::gen::arbitrary<bool>()) x.coeffs() = -x.coeffs();
  const std::vector<Eigen::Vector3d> v = exp_map_series(q);
  for (int t = 1; t < frames; ++t) {
    const double step = geodesic_angle(q[t - 1], q[t]);
    const double phi =
        std::min(std::max(v[t].norm(), v[t - 1].norm()) + step, 2 * std::numbers::pi - 0.3);
    const double kappa = phi < 1e-6 ? 1.0 : phi / (2 * std::sin(phi / 2));
    RC_ASSERT(geodesic_angle(exp_map(v[t]), q[t]) < 1e-12);
    RC_ASSERT((v[t] - v[t - 1]).norm() <= kappa * step * (1 + 1e-6) + 1e-12);
  }
}

// Along the axis direction (pure angle change), the jump equals the geodesic step.
RC_GTEST_PROP(UnwrapProperty, JumpEqualsStepForRotationsAboutOneAxis, ()) {
  const Eigen::Vector3d axis = test::random_axis();
  double angle = test::uniform(-std::numbers::pi, std::numbers::pi);
  std::vector<Eigen::Quaterniond> q;
  for (int t = 0; t < 40; ++t) {
    q.push_back(exp_map((angle * axis).eval()));
    angle += test::uniform(-0.3, 0.3);
  }
  const std::vector<Eigen::Vector3d> v = exp_map_series(q);
  for (int t = 1; t < 40; ++t)
    RC_ASSERT((v[t] - v[t - 1]).norm() <= geodesic_angle(q[t - 1], q[t]) + 1e-9);
}

}  // namespace
}  // namespace locoid
