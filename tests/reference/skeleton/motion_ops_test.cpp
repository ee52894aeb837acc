#include "reference/skeleton/motion_ops.hpp"

#include <gtest/gtest.h>
#include <rapidcheck/gtest.h>

#include <random>
#include <string>
#include <utility>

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

TEST(TimeWindow, KeepsTheFramesWhoseTimesLieInTheWindow) {
  const Skeleton s = canonical_skeleton();
  const Motion m = smooth_motion(s, 994, 1.0 / 120, 7);  // CMU 131_01's length and rate
  const Motion w = time_window(m, 3.8, 7.0);
  EXPECT_EQ(w.frame_time_s, m.frame_time_s);
  ASSERT_EQ(w.frames(), 840 - 456 + 1);  // frames 456 .. 840: 3.8 and 7.0 s are on frames
  EXPECT_EQ(w.values, m.values.middleRows(456, w.frames()));
  const Motion to_end = time_window(m, 8.0, 100);  // an end past the last frame: the last one
  EXPECT_EQ(to_end.frames(), 994 - 960);
  EXPECT_EQ(to_end.values.bottomRows(1), m.values.bottomRows(1));
}

TEST(TimeWindow, RejectsEmptyReversedAndNonFiniteWindowsNamingTheDuration) {
  const Skeleton s = canonical_skeleton();
  const Motion m = smooth_motion(s, 31, 0.1, 1);  // 3 s
  for (const auto& [a, b] : {std::pair{2.0, 1.0},
                             {1.0, 1.0},
                             {-1.0, 1.0},
                             {NAN, 1.0},
                             {0.0, INFINITY},
                             {3.0, 4.0},
                             {1.01, 1.09},
                             {1e300, 2e300}})
    try {
      time_window(m, a, b);
      ADD_FAILURE() << "accepted [" << a << ", " << b << "]";
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find("3.000000 s (31 frames)"), std::string::npos)
          << e.what();
    }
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
