// The capture stage (reference/locomotion/capture.hpp) and the trajectory helpers
// (trajectory.hpp) on procedural walks.
#include "reference/locomotion/capture.hpp"

#include <gtest/gtest.h>

#include <stdexcept>
#include <string>

#include "reference/locomotion/trajectory.hpp"
#include "reference/skeleton/chains.hpp"
#include "tests/reference/locomotion/procedural_captures.hpp"

namespace locoid {
namespace {

TEST(Capture, AtFrameTimeKeepsARateWithinItsPrintedPrecisionAndResamplesOthers) {
  const Capture c = test::procedural_captures(1, 3, 1.0 / 60.0).front();
  // 1e-7 s off: a BVH's 7 printed digits, the same rate.
  EXPECT_EQ(at_frame_time(c, c.motion.frame_time_s + 1e-7).motion.values, c.motion.values);
  EXPECT_EQ(at_frame_time(c, 0).motion.values, c.motion.values);  // 0 keeps the capture's own
  const Capture slow = at_frame_time(c, 1.0 / 30.0);
  EXPECT_DOUBLE_EQ(slow.motion.frame_time_s, 1.0 / 30.0);
  EXPECT_NEAR(slow.motion.frames(), (c.motion.frames() - 1) / 2 + 1, 1);
  EXPECT_EQ(slow.name, c.name);
}

TEST(Capture, PosePelvisIsForwardKinematicsOfThePelvis) {
  const Capture c = test::procedural_captures(1, 3).front();
  const int pelvis = assign_chains(c.skeleton, &c.motion).pelvis;
  const PreparedCapture p = prepare_capture(c, 0, pelvis);
  ASSERT_EQ(p.pelvis_position.cols(), c.motion.frames());
  for (int t : {0, 7, c.motion.frames() - 1}) {
    const Pose pose = forward_kinematics(c.skeleton, c.motion, t);
    EXPECT_EQ(Eigen::Vector3d(p.pelvis_position.col(t)),
              pose.world_p[static_cast<std::size_t>(pelvis)]);
    EXPECT_TRUE(p.pelvis_rotation[static_cast<std::size_t>(t)].isApprox(
        pose.world_q[static_cast<std::size_t>(pelvis)], 0));
  }
}

TEST(Capture, AnotherLayoutIsRefusedNamingTheJoint) {
  const Capture a = test::procedural_captures(1, 3).front();
  Skeleton other;
  for (Joint j : a.skeleton.joints()) {
    if (other.size() == 3) j.name = "Elsewhere";
    other.add_joint(j);
  }
  try {
    check_same_layout(a.skeleton, "a.bvh", other, "learn: b.bvh");
    ADD_FAILURE() << "accepted another layout";
  } catch (const std::invalid_argument& e) {
    const std::string m = e.what();
    EXPECT_EQ(m.rfind("learn: b.bvh: joint 3", 0), 0u) << m;
    EXPECT_NE(m.find("'Elsewhere'"), std::string::npos) << m;
    EXPECT_NE(m.find("hint: every capture must use one skeleton (a.bvh's)"), std::string::npos);
  }
}

TEST(Trajectory, MeanHorizontalSpeedIgnoresTheBob) {
  Eigen::Matrix3Xd X(3, 31);
  for (Eigen::Index t = 0; t < 31; ++t) X.col(t) << 0.04 * t, 0.9 + 0.02 * (t % 2), 0.03 * t;
  EXPECT_NEAR(mean_horizontal_speed(X, 0.1), 0.5, 1e-12);  // 5 cm per 0.1 s
  EXPECT_EQ(mean_horizontal_speed(X.leftCols(1), 0.1), 0);
  EXPECT_NO_THROW(check_trajectory({X, Eigen::VectorXd::Zero(31)}, "walk"));
  EXPECT_THROW(check_trajectory({X, Eigen::VectorXd::Zero(30)}, "walk"), std::invalid_argument);
}

}  // namespace
}  // namespace locoid
