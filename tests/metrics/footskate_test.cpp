#include "metrics/footskate.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <numbers>

#include "reference/io/bvh.hpp"
#include "synthetic/walker.hpp"
#include "tests/data_dir.hpp"

namespace locoid::metrics {
namespace {

// The canonical skeleton in its rest pose for `frames` frames, the pelvis at height 0.95 m (toe
// joints 2 cm above Y = 0) moving along +X by x(f); heights y(f) are added to the pelvis.
struct Sliding {
  Skeleton skeleton = canonical_skeleton();
  ChainAssignment chains = assign_chains(skeleton);
  Motion motion;
  Sliding(int frames, double frame_time_s, double speed_m_s) {
    motion.frame_time_s = frame_time_s;
    motion.values = Eigen::MatrixXd::Zero(frames, skeleton.channel_count());
    for (int f = 0; f < frames; ++f) {
      motion.values(f, 0) = speed_m_s * f * frame_time_s;
      motion.values(f, 1) = 0.95;
    }
  }
};

TEST(Footskate, TheFootIsTheToeJoint) {
  const Sliding s(2, 0.1, 0);
  EXPECT_EQ(s.skeleton.joint(foot_joint(s.chains, Chain::kLeftLeg)).name, "left_toe");
  EXPECT_EQ(s.skeleton.joint(foot_joint(s.chains, Chain::kRightLeg)).name, "right_toe");
}

TEST(Footskate, ConstantSlideHandComputed) {
  // Both feet on the floor in every frame, sliding at 1 m/s: every step skates.
  const Sliding fast(61, 1.0 / 60, 1.0);
  const Footskate a = footskate(fast.skeleton, fast.chains, fast.motion, 1.0);
  EXPECT_DOUBLE_EQ(a.skate_ratio, 1.0);
  EXPECT_EQ(a.left.contact_frames, 60);
  EXPECT_EQ(a.right.contact_frames, 60);
  EXPECT_NEAR(a.contact_speed_cm_s, 100, 1e-9);
  EXPECT_NEAR(a.left.contact_speed_cm_s, 100, 1e-9);
  // 0.4 m/s is below the 0.5 m/s threshold, unless the threshold is a parameter set lower.
  const Sliding slow(61, 1.0 / 60, 0.4);
  EXPECT_EQ(footskate(slow.skeleton, slow.chains, slow.motion, 1.0).skate_ratio, 0);
  EXPECT_NEAR(footskate(slow.skeleton, slow.chains, slow.motion, 1.0).contact_speed_cm_s, 40, 1e-9);
  FootskateParams low;
  low.skate_speed_m_s = 0.3;
  EXPECT_EQ(footskate(slow.skeleton, slow.chains, slow.motion, 1.0, low).skate_ratio, 1.0);
}

TEST(Footskate, SpeedsUseTheFrameTime) {
  // The same 1 m/s slide sampled at 30 and at 120 fps: the same speed.
  for (const double fps : {30.0, 120.0}) {
    const Sliding s(40, 1 / fps, 1.0);
    EXPECT_NEAR(footskate(s.skeleton, s.chains, s.motion, 1.0).contact_speed_cm_s, 100, 1e-9)
        << fps;
  }
  // File units: the same motion in centimetres, scored with 0.01 m per unit.
  Sliding cm(40, 1.0 / 60, 1.0);
  cm.skeleton.scale(100);
  cm.motion.values.leftCols(3) *= 100;
  EXPECT_NEAR(footskate(cm.skeleton, cm.chains, cm.motion, 0.01).contact_speed_cm_s, 100, 1e-9);
}

TEST(Footskate, ContactNeedsBothFramesBelowTheHeight) {
  // Frames 0..19 on the floor, 20..39 lifted by 6 cm (> 5 cm above the clip's floor): steps
  // 0..18 are contacts, step 19 (floor -> lifted) and later are not.
  Sliding s(40, 1.0 / 60, 1.0);
  s.motion.values.col(1).tail(20).array() += 0.06;
  const Footskate a = footskate(s.skeleton, s.chains, s.motion, 1.0);
  EXPECT_EQ(a.left.contact_frames, 19);
  EXPECT_NEAR(a.skate_ratio, 19.0 / 39, 1e-12);
  // The floor is the clip's own: the whole clip 1 m higher scores the same.
  s.motion.values.col(1).array() += 1.0;
  EXPECT_EQ(footskate(s.skeleton, s.chains, s.motion, 1.0).left.contact_frames, 19);
  FootskateParams high;
  high.contact_height_m = 0.07;
  EXPECT_EQ(footskate(s.skeleton, s.chains, s.motion, 1.0, high).left.contact_frames, 39);
}

TEST(Footskate, OneFastStepIsNotSkatingInTheMovingAverage) {
  // Still, except one step of 2 m/s: above 0.5 m/s in that step, but its 5-step average is
  // 0.4 m/s, so it does not skate; with a 1-step window it does.
  Sliding s(30, 0.1, 0.0);
  s.motion.values.col(0).tail(15).array() += 0.2;  // step 14 moves 0.2 m in 0.1 s
  EXPECT_EQ(footskate(s.skeleton, s.chains, s.motion, 1.0).skate_ratio, 0);
  FootskateParams no_average;
  no_average.moving_average_frames = 1;
  EXPECT_NEAR(
      footskate(s.skeleton, s.chains, s.motion, 1.0, no_average).skate_ratio, 1.0 / 29, 1e-12);
}

TEST(Footskate, WalkerGroundTruthHasNoSkatingAndTheSlidMotionHas) {
  synthetic::WalkerParams p;
  p.path.segments = {LineSegment{5.0}, ArcSegment{2.0, std::numbers::pi / 2}};
  const synthetic::WalkTrial t = synthetic::make_walk_trial(p);
  const ChainAssignment chains = assign_chains(t.skeleton, &t.motion);
  const Footskate truth = footskate(t.skeleton, chains, t.motion, 1.0);
  // The anchored toe keeps its ground position exactly and the double-support foot is held by
  // IK to the bisection's precision (1e-12 m): no step skates, the contact speed is ~1e-11 cm/s.
  // The bound allows 1 mm/s of rounding in the Euler round trip of the channels.
  EXPECT_EQ(truth.skate_ratio, 0);
  EXPECT_LT(truth.contact_speed_cm_s, 0.1);
  // Each foot is in contact for about half the cycle (stance 60 % less the heel-strike steps).
  EXPECT_GT(truth.left.contact_frames, t.motion.frames() / 3);
  // The whole body slid forward at 1 m/s: every stance foot slides, and is flagged.
  Motion slid = t.motion;
  for (int f = 0; f < slid.frames(); ++f) slid.values(f, 0) += 1.0 * f * slid.frame_time_s;
  const Footskate bad = footskate(t.skeleton, chains, slid, 1.0);
  EXPECT_GT(bad.skate_ratio, 0.5);
  EXPECT_GT(bad.contact_speed_cm_s, 60);
}

TEST(Footskate, RandomWalkerTrialsAreNearlyFree) {
  // Measured on these 6 trials: ratios 0 .. 1.2 % and contact speeds up to 6.2 cm/s, from swing
  // steps whose toe dips below the 5 cm contact height when the joint noise lowers the swing
  // foot, or in a turn the lean lowers the inside hip; never from a stance foot (their median
  // speed is 0: gait_metrics_tool on `locoid synth walk --trials 6 --seed 7`). The bounds allow
  // a quarter more.
  for (const synthetic::WalkerParams& p : synthetic::random_walker_params(6, 7)) {
    const synthetic::WalkTrial t = synthetic::make_walk_trial(p);
    const Footskate fs = footskate(t.skeleton, assign_chains(t.skeleton, &t.motion), t.motion, 1.0);
    EXPECT_LT(fs.skate_ratio, 0.015);
    EXPECT_LT(fs.contact_speed_cm_s, 7.5);
  }
}

TEST(Footskate, RealCapturesScoreTheirSwingingToes) {
  // Pins the metric on real data (docs/locomotion_data.md). In the Bandai walks the swinging toe
  // joint stays within 5 cm of the floor in early and late swing while it moves fast (20 of the
  // left toe's 29 contact steps above 0.5 m/s move at more than 2.5 m/s, a swing speed), so the
  // ratio is far from 0 for real walking. Measured: Bandai walk 001 at 30 fps 0.294 (contact
  // speed 58 cm/s), CMU 131_01 at 120 fps 0.063 (17.6 cm/s); the bounds allow a 20 % change.
  const std::filesystem::path data = locoid::test::data_dir();
  const auto bandai = data / "mocap/bandai_namco_dataset2/dataset-2_walk_normal_001.bvh";
  const auto cmu = data / "mocap/cmu_subject131_bvh11/131_01.bvh";
  if (!std::filesystem::exists(bandai) || !std::filesystem::exists(cmu))
    GTEST_SKIP() << "no captures under " << data << " (scripts/fetch_data.sh, docs/data.md)";
  struct Case {
    std::filesystem::path file;
    double ratio, speed_cm_s;
  };
  for (const Case& c : {Case{bandai, 0.294, 58.5}, Case{cmu, 0.063, 17.6}}) {
    const io::BvhFile b = io::read_bvh(c.file);
    const ChainAssignment chains = assign_chains(b.skeleton, &b.motion);
    const double mpu = estimate_units(b.skeleton, b.motion, chains).meters_per_unit;
    const Footskate fs = footskate(b.skeleton, chains, b.motion, mpu);
    EXPECT_NEAR(fs.skate_ratio, c.ratio, 0.2 * c.ratio) << c.file;
    EXPECT_NEAR(fs.contact_speed_cm_s, c.speed_cm_s, 0.2 * c.speed_cm_s) << c.file;
  }
}

TEST(Footskate, RejectsBadInput) {
  const Sliding one(1, 0.1, 0);
  EXPECT_THROW(footskate(one.skeleton, one.chains, one.motion, 1.0), std::invalid_argument);
  const Sliding s(10, 0.1, 0);
  EXPECT_THROW(footskate(s.skeleton, s.chains, s.motion, 0.0), std::invalid_argument);
  FootskateParams bad;
  bad.moving_average_frames = 0;
  EXPECT_THROW(footskate(s.skeleton, s.chains, s.motion, 1.0, bad), std::invalid_argument);
  Motion zero_dt = s.motion;
  zero_dt.frame_time_s = 0;
  EXPECT_THROW(footskate(s.skeleton, s.chains, zero_dt, 1.0), std::invalid_argument);
}

}  // namespace
}  // namespace locoid::metrics
