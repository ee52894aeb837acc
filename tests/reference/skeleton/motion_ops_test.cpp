#include "reference/skeleton/motion_ops.hpp"

#include <gtest/gtest.h>
#include <rapidcheck/gtest.h>

#include <random>

#include "reference/rotation/rotation.hpp"
#include "reference/skeleton/chains.hpp"

namespace locoid {
namespace {

// A smooth random motion on the canonical skeleton.
Motion smooth_motion(const Skeleton& s, int frames, double dt, unsigned seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> U(-1, 1);
  Motion m;
  m.frame_time_s = dt;
  m.values.resize(frames, s.channel_count());
  for (int c = 0; c < s.channel_count(); ++c) {
    const double a = 40 * U(rng), w = 3 * U(rng), ph = 3 * U(rng), b = 20 * U(rng);
    for (int f = 0; f < frames; ++f) m.values(f, c) = b + a * std::sin(w * f * dt + ph);
  }
  return m;
}

double max_position_difference(
    const Skeleton& a, const Motion& ma, const Skeleton& b, const Motion& mb, int fa, int fb) {
  const Pose pa = forward_kinematics(a, ma, fa), pb = forward_kinematics(b, mb, fb);
  double d = 0;
  for (std::size_t j = 0; j < pa.world_p.size(); ++j)
    d = std::max(d, (pa.world_p[j] - pb.world_p[j]).norm());
  return d;
}

TEST(Resample, SameFrameTimeIsIdentityAndSubsamplingHitsTheFrames) {
  const Skeleton s = canonical_skeleton();
  const Motion m = smooth_motion(s, 121, 1.0 / 120, 3);
  const Motion same = resample(s, m, m.frame_time_s);
  ASSERT_EQ(same.frames(), m.frames());
  for (int f = 0; f < m.frames(); ++f)
    EXPECT_LT(max_position_difference(s, m, s, same, f, f), 1e-12);
  const Motion slow = resample(s, m, 1.0 / 30);
  ASSERT_EQ(slow.frames(), 31);
  for (int f = 0; f < slow.frames(); ++f)
    EXPECT_LT(max_position_difference(s, m, s, slow, 4 * f, f), 1e-9) << f;
}

TEST(Resample, MidpointIsTheSlerpMidpoint) {
  const Skeleton s = canonical_skeleton();
  const Motion m = smooth_motion(s, 2, 1.0, 5);
  const Motion fine = resample(s, m, 0.5);
  ASSERT_EQ(fine.frames(), 3);
  const auto q0 = local_rotations(s, m.values.row(0).transpose());
  const auto q1 = local_rotations(s, m.values.row(1).transpose());
  const auto qm = local_rotations(s, fine.values.row(1).transpose());
  for (std::size_t j = 0; j < q0.size(); ++j)
    EXPECT_LT(geodesic_angle(q0[j].slerp(0.5, q1[j]), qm[j]), 1e-12) << j;
}

TEST(Resample, RejectsBadFrameTimes) {
  const Skeleton s = canonical_skeleton();
  const Motion m = smooth_motion(s, 4, 0.1, 1);
  EXPECT_THROW(resample(s, m, 0), std::invalid_argument);
  EXPECT_THROW(resample(s, m, NAN), std::invalid_argument);
  EXPECT_THROW(resample(s, m, 1e-12), std::invalid_argument);
}

TEST(RotationOrder, EveryTaitBryanOrderKeepsForwardKinematics) {
  const Skeleton s = canonical_skeleton();
  const Motion m = smooth_motion(s, 50, 1.0 / 30, 9);
  for (EulerOrder order : kAllEulerOrders) {
    Skeleton s2 = s;
    Motion m2 = m;
    if (!is_tait_bryan(order)) {
      EXPECT_THROW(set_rotation_order(s2, m2, order), std::invalid_argument);
      continue;
    }
    set_rotation_order(s2, m2, order);
    EXPECT_EQ(rotation_order(s2.joint(3)), order);
    for (int f = 0; f < m.frames(); ++f)
      ASSERT_LT(max_position_difference(s, m, s2, m2, f, f), 1e-12) << to_string(order);
    // Continuous Euler curves: no 360-degree jumps between frames.
    const double max_step =
        (m2.values.bottomRows(49) - m2.values.topRows(49)).cwiseAbs().maxCoeff();
    EXPECT_LT(max_step, 90.0) << to_string(order);
  }
}

}  // namespace
}  // namespace locoid
