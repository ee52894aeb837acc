#include "metrics/motion_scores.hpp"

#include <gtest/gtest.h>
#include <rapidcheck/gtest.h>

#include <cmath>
#include <numbers>

#include "reference/locomotion/path.hpp"
#include "reference/rotation/euler.hpp"
#include "synthetic/walker.hpp"

namespace locoid::metrics {
namespace {

// Angles go through degrees -> Euler -> quaternion -> atan2: a few ulps of 180 deg.
constexpr double kAngleTol_deg = 1e-9;
// Positions of metre-sized chains through the same conversions, in mm.
constexpr double kPositionTol_mm = 1e-9;

const synthetic::WalkTrial& trial() {
  static const synthetic::WalkTrial t = [] {
    synthetic::WalkerParams p;
    p.path.segments = {LineSegment{2.0}, ArcSegment{1.5, 1.0}};
    p.noise_deg = 1.0;
    return synthetic::make_walk_trial(p);
  }();
  return t;
}

// The whole motion turned by `yaw` about +Y and moved by `shift` (pelvis channels only).
Motion moved(const Motion& motion, double yaw, const Eigen::Vector3d& shift) {
  Motion out = motion;
  const Eigen::Quaterniond turn(Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitY()));
  for (int f = 0; f < motion.frames(); ++f) {
    const Eigen::Vector3d p = motion.values.row(f).head<3>().transpose();
    out.values.row(f).head<3>() = (turn * p + shift).transpose();
    const Eigen::Vector3d zxy =
        motion.values.row(f).segment<3>(3).transpose() * std::numbers::pi / 180;
    const Eigen::Matrix3d R =
        turn.toRotationMatrix() * to_matrix(EulerAngles{EulerOrder::kZXY, zxy});
    out.values.row(f).segment<3>(3) =
        (to_euler_closest(R, EulerOrder::kZXY, zxy).angles_rad * 180 / std::numbers::pi)
            .transpose();
  }
  return out;
}

TEST(AngleStats, HandComputed) {
  std::vector<double> a;
  for (int i = 0; i <= 100; ++i) a.push_back(100 - i);  // unsorted on purpose
  const AngleStats s = angle_stats(a);
  EXPECT_DOUBLE_EQ(s.mean_deg, 50);
  EXPECT_DOUBLE_EQ(s.max_deg, 100);
  EXPECT_DOUBLE_EQ(s.p95_deg, 95);  // rank 0.95 * 100 exactly
  EXPECT_NEAR(s.rms_deg, std::sqrt(100.0 * 101 * 201 / 6 / 101), 1e-12);
  EXPECT_DOUBLE_EQ(angle_stats({1, 3}).p95_deg, 2.9);  // rank 0.95 between 1 and 3
  EXPECT_EQ(angle_stats({}).max_deg, 0);
}

TEST(JointAngleError, ZeroForIdenticalMotions) {
  const synthetic::WalkTrial& t = trial();
  const ChainAssignment chains = assign_chains(t.skeleton, &t.motion);
  const JointAngleError e = joint_angle_error(t.skeleton, chains, t.motion, t.motion);
  EXPECT_EQ(e.all.max_deg, 0);
  ASSERT_EQ(e.per_joint.size(), 23u);  // pelvis + 22 chain joints
  EXPECT_EQ(e.per_joint.front().first, "pelvis");
  ASSERT_EQ(e.per_chain.size(), 5u);
  EXPECT_EQ(e.per_chain[0].first, "right_leg");
  EXPECT_EQ(mean_joint_position_error_mm(t.skeleton, chains, t.motion, t.motion, 1.0), 0);
}

RC_GTEST_PROP(JointAngleErrorProperty, InvariantToHeadingAndTranslation, ()) {
  const synthetic::WalkTrial& t = trial();
  const ChainAssignment chains = assign_chains(t.skeleton, &t.motion);
  const double yaw = *rc::gen::inRange(-314, 314) * 1e-2;
  const Eigen::Vector3d shift(*rc::gen::inRange(-500, 500) * 1e-2,
                              *rc::gen::inRange(-50, 50) * 1e-2,
                              *rc::gen::inRange(-500, 500) * 1e-2);
  const Motion other = moved(t.motion, yaw, shift);
  const JointAngleError e = joint_angle_error(t.skeleton, chains, t.motion, other);
  RC_ASSERT(e.all.max_deg < kAngleTol_deg);
  RC_ASSERT(mean_joint_position_error_mm(t.skeleton, chains, t.motion, other, 1.0) <
            kPositionTol_mm);
}

TEST(JointAngleError, KnownPerturbationGivesItsAngle) {
  const synthetic::WalkTrial& t = trial();
  const ChainAssignment chains = assign_chains(t.skeleton, &t.motion);
  // Every frame's right knee turned by 10 degrees more about its own X axis: that joint's error
  // is 10 degrees in every frame, every other joint's 0.
  Motion bent = t.motion;
  const int knee = *t.skeleton.find("right_knee");
  const int c = t.skeleton.first_channel(knee);
  for (int f = 0; f < bent.frames(); ++f) {
    const Eigen::Vector3d zxy =
        bent.values.row(f).segment<3>(c).transpose() * std::numbers::pi / 180;
    const Eigen::Matrix3d R =
        to_matrix(EulerAngles{EulerOrder::kZXY, zxy}) *
        Eigen::AngleAxisd(10 * std::numbers::pi / 180, Eigen::Vector3d::UnitX()).toRotationMatrix();
    bent.values.row(f).segment<3>(c) =
        (to_euler_closest(R, EulerOrder::kZXY, zxy).angles_rad * 180 / std::numbers::pi)
            .transpose();
  }
  const JointAngleError e = joint_angle_error(t.skeleton, chains, t.motion, bent);
  for (const auto& [name, stats] : e.per_joint) {
    const double expected = name == "right_knee" ? 10 : 0;
    EXPECT_NEAR(stats.mean_deg, expected, kAngleTol_deg) << name;
    EXPECT_NEAR(stats.max_deg, expected, kAngleTol_deg) << name;
  }
  EXPECT_NEAR(e.per_chain[0].second.mean_deg, 10.0 / 4, kAngleTol_deg);  // 1 of 4 leg joints
  EXPECT_NEAR(e.per_chain[1].second.max_deg, 0, kAngleTol_deg);
  EXPECT_NEAR(e.all.mean_deg, 10.0 / 23, kAngleTol_deg);
  EXPECT_NEAR(e.all.rms_deg, std::sqrt(100.0 / 23), kAngleTol_deg);
  EXPECT_NEAR(e.all.max_deg, 10, kAngleTol_deg);
}

RC_GTEST_PROP(JointAngleErrorProperty, AnyJointTurnedByAnAngleScoresThatAngle, ()) {
  // One chain joint's local rotation turned, in every frame, by theta about a random axis of
  // its own frame: that joint scores theta in every frame, every other joint 0.
  const synthetic::WalkTrial& t = trial();
  const ChainAssignment chains = assign_chains(t.skeleton, &t.motion);
  const int joint = *rc::gen::inRange(1, t.skeleton.size());
  const double theta_deg = *rc::gen::inRange(1, 1700) * 0.1;
  const Eigen::Vector3d axis = Eigen::Vector3d(*rc::gen::inRange(-100, 100) + 0.5,
                                               *rc::gen::inRange(-100, 100),
                                               *rc::gen::inRange(-100, 100))
                                   .normalized();
  Motion turned = t.motion;
  const int c = t.skeleton.first_channel(joint);
  for (int f = 0; f < turned.frames(); ++f) {
    const Eigen::Vector3d zxy =
        turned.values.row(f).segment<3>(c).transpose() * std::numbers::pi / 180;
    const Eigen::Matrix3d R =
        to_matrix(EulerAngles{EulerOrder::kZXY, zxy}) *
        Eigen::AngleAxisd(theta_deg * std::numbers::pi / 180, axis).toRotationMatrix();
    turned.values.row(f).segment<3>(c) =
        (to_euler_closest(R, EulerOrder::kZXY, zxy).angles_rad * 180 / std::numbers::pi)
            .transpose();
  }
  const JointAngleError e = joint_angle_error(t.skeleton, chains, t.motion, turned);
  for (const auto& [name, stats] : e.per_joint) {
    const double expected = name == t.skeleton.joint(joint).name ? theta_deg : 0;
    RC_ASSERT(std::abs(stats.mean_deg - expected) < kAngleTol_deg);
    RC_ASSERT(std::abs(stats.max_deg - expected) < kAngleTol_deg);
  }
}

TEST(MeanJointPositionError, KnownPerturbationInTheRestPose) {
  // Rest pose; the right knee bent by theta: the ankle moves on a circle of radius 0.40 m about
  // the knee, the toe on one of radius |(0, -0.47, 0.13)|: chords 2 r sin(theta / 2). Averaged
  // over the 22 chain joints, in mm.
  const Skeleton s = canonical_skeleton();
  Motion rest;
  rest.values = Eigen::MatrixXd::Zero(3, s.channel_count());
  rest.values.col(1).setConstant(0.95);
  const ChainAssignment chains = assign_chains(s);
  Motion bent = rest;
  const double theta = 30 * std::numbers::pi / 180;
  bent.values.col(s.first_channel(*s.find("right_knee")) + 1).setConstant(30);  // Xrotation
  const double chord = 2 * std::sin(theta / 2);
  const double expected_mm = 1000 * chord * (0.40 + std::hypot(0.47, 0.13)) / 22;
  EXPECT_NEAR(mean_joint_position_error_mm(s, chains, rest, bent, 1.0), expected_mm, 1e-9);
  // In centimetre units the same motion, scaled, gives the same millimetres.
  Skeleton s_cm = s;
  s_cm.scale(100);
  Motion rest_cm = rest, bent_cm = bent;
  rest_cm.values.col(1) *= 100;
  bent_cm.values.col(1) *= 100;
  EXPECT_NEAR(
      mean_joint_position_error_mm(s_cm, chains, rest_cm, bent_cm, 0.01), expected_mm, 1e-9);
}

TEST(JointAngleError, RejectsMismatchedMotions) {
  const synthetic::WalkTrial& t = trial();
  const ChainAssignment chains = assign_chains(t.skeleton, &t.motion);
  Motion shorter = t.motion;
  shorter.values.conservativeResize(t.motion.frames() - 1, Eigen::NoChange);
  EXPECT_THROW(joint_angle_error(t.skeleton, chains, t.motion, shorter), std::invalid_argument);
  Motion narrow = t.motion;
  narrow.values.conservativeResize(Eigen::NoChange, 10);
  EXPECT_THROW(joint_angle_error(t.skeleton, chains, narrow, t.motion), std::invalid_argument);
  Motion nan = t.motion;
  nan.values(3, 7) = NAN;
  EXPECT_THROW(mean_joint_position_error_mm(t.skeleton, chains, t.motion, nan, 1),
               std::invalid_argument);
  EXPECT_THROW(mean_joint_position_error_mm(t.skeleton, chains, t.motion, t.motion, 0),
               std::invalid_argument);
}

}  // namespace
}  // namespace locoid::metrics
