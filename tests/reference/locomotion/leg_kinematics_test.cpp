// The legs' poses straight from a walk (reference/locomotion/leg_kinematics.hpp).
#include "reference/locomotion/leg_kinematics.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <vector>

#include "reference/locomotion/learn.hpp"
#include "tests/reference/locomotion/bandai_captures.hpp"
#include "tests/reference/locomotion/procedural_captures.hpp"

namespace locoid {
namespace {

// The largest position (file units) and rotation (radians) difference, over the frames and the
// pelvis and leg joints, between LegKinematics and forward kinematics of the walk's BVH motion.
std::pair<double, double> largest_difference(const LocomotionModel& model, const Walk& walk) {
  const Motion motion = walk_motion(model, walk);
  LegKinematics legs(model, walk);
  std::vector<int> joints = {model.chains.pelvis};
  for (Chain c : {Chain::kRightLeg, Chain::kLeftLeg})
    for (int j : model.chains.chain(c)) joints.push_back(j);
  double position = 0, rotation = 0;
  for (int t = 0; t < motion.frames(); ++t) {
    legs.pose(t);
    const Pose p = forward_kinematics(model.skeleton, motion, t);
    for (int j : joints) {
      const auto k = static_cast<std::size_t>(j);
      position = std::max(position, (legs.position(j) - p.world_p[k]).norm());
      rotation = std::max(rotation, legs.rotation(j).angularDistance(p.world_q[k]));
    }
  }
  return {position, rotation};
}

// 1e-9: the Euler round trip of compose_motion and forward_kinematics rounds at ~1e-15 per joint;
// a wrong rotation source or translation is off by centimetres or degrees.
constexpr double kTolerance = 1e-9;

TEST(LegKinematics, PosesTheLegsAsForwardKinematicsOfTheWalkDoes) {
  const LocomotionModel model = learn_locomotion(test::procedural_captures(6, 7), {});
  const auto [position, rotation] = largest_difference(model, test::walk_line(model, 6, 1.3).walk);
  EXPECT_LT(position, kTolerance);
  EXPECT_LT(rotation, kTolerance);
}

TEST(LegKinematics, OnBandaiSkeletonsWithTheirStaticRoot) {
  // Bandai's pelvis hangs below a static root, with joint frames turned from the BVH axes.
  const std::vector<Capture> captures = test::bandai_captures(4);
  if (captures.empty()) GTEST_SKIP() << "no captures under " << test::bandai_dir();
  const LocomotionModel model = learn_locomotion(captures, {});
  const auto [position, rotation] = largest_difference(model, test::walk_line(model, 6, 1.1).walk);
  EXPECT_LT(position, kTolerance);
  EXPECT_LT(rotation, kTolerance);
}

}  // namespace
}  // namespace locoid
