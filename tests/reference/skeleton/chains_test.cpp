#include "reference/skeleton/chains.hpp"

#include <gtest/gtest.h>

namespace locoid {
namespace {

std::vector<std::string> names(const Skeleton& s, const std::vector<int>& joints) {
  std::vector<std::string> r;
  for (int j : joints) r.push_back(s.joint(j).name);
  return r;
}

using Names = std::vector<std::string>;

TEST(Chains, CanonicalSkeletonHas23JointsInFiveChains) {
  const Skeleton s = canonical_skeleton();
  ASSERT_EQ(s.size(), 23);
  const ChainAssignment ch = assign_chains(s);
  EXPECT_EQ(ch.naming, "locoid");
  EXPECT_EQ(s.joint(ch.pelvis).name, "pelvis");
  EXPECT_EQ(names(s, ch.chain(Chain::kRightLeg)),
            (Names{"right_hip", "right_knee", "right_ankle", "right_toe"}));
  EXPECT_EQ(names(s, ch.chain(Chain::kLeftLeg)),
            (Names{"left_hip", "left_knee", "left_ankle", "left_toe"}));
  EXPECT_EQ(names(s, ch.chain(Chain::kSpine)),
            (Names{"lower_back", "spine", "chest", "lower_neck", "upper_neck", "head"}));
  EXPECT_EQ(names(s, ch.chain(Chain::kRightArm)),
            (Names{"right_clavicle", "right_shoulder", "right_elbow", "right_wrist"}));
  EXPECT_EQ(names(s, ch.chain(Chain::kLeftArm)),
            (Names{"left_clavicle", "left_shoulder", "left_elbow", "left_wrist"}));
  EXPECT_TRUE(ch.dropped.empty());
  EXPECT_TRUE(ch.warnings.empty());
  // Units: the canonical skeleton is in meters.
  Motion m;
  const UnitsEstimate u = estimate_units(s, m, ch);
  EXPECT_EQ(u.unit, "m");
  EXPECT_NEAR(u.hip_height, 0.93, 1e-9);
}

// A Mixamo-like skeleton with fingers and end joints, names under a "mixamorig:" prefix.
Skeleton mixamo_like() {
  Skeleton s;
  auto add = [&](const std::string& name, const std::string& parent, Eigen::Vector3d off) {
    Joint j;
    j.name = "mixamorig:" + name;
    j.parent = parent.empty() ? -1 : *s.find("mixamorig:" + parent);
    j.offset = off;
    j.channels = {Channel::kZrotation, Channel::kXrotation, Channel::kYrotation};
    s.add_joint(j);
  };
  add("Hips", "", {0, 100, 0});
  add("Spine", "Hips", {0, 10, 0});
  add("Spine1", "Spine", {0, 10, 0});
  add("Spine2", "Spine1", {0, 10, 0});
  add("Neck", "Spine2", {0, 15, 0});
  add("Head", "Neck", {0, 10, 0});
  add("HeadTop_End", "Head", {0, 18, 0});
  for (const std::string side : {"Left", "Right"}) {
    const double x = side == "Left" ? 1 : -1;
    add(side + "Shoulder", "Spine2", {x * 5, 12, 0});
    add(side + "Arm", side + "Shoulder", {x * 12, 0, 0});
    add(side + "ForeArm", side + "Arm", {x * 27, 0, 0});
    add(side + "Hand", side + "ForeArm", {x * 25, 0, 0});
    for (const std::string finger : {"Thumb", "Index", "Middle"}) {
      add(side + "Hand" + finger + "1", side + "Hand", {x * 3, 0, 1});
      add(side + "Hand" + finger + "2", side + "Hand" + finger + "1", {x * 3, 0, 0});
    }
  }
  for (const std::string side : {"Left", "Right"}) {
    const double x = side == "Left" ? 1 : -1;
    add(side + "UpLeg", "Hips", {x * 9, -6, 0});
    add(side + "Leg", side + "UpLeg", {0, -42, 0});
    add(side + "Foot", side + "Leg", {0, -42, 0});
    add(side + "ToeBase", side + "Foot", {0, -8, 12});
    add(side + "Toe_End", side + "ToeBase", {0, 0, 8});
  }
  return s;
}

TEST(Chains, MixamoLikeSkeletonWithFingersAndEndJoints) {
  const Skeleton s = mixamo_like();
  Motion m;
  m.values = Eigen::MatrixXd::Zero(3, s.channel_count());
  // Every joint but the end joints moves.
  for (int j = 0; j < s.size(); ++j)
    if (s.joint(j).name.find("_End") == std::string::npos) m.values(1, s.first_channel(j)) = 5;
  const ChainAssignment ch = assign_chains(s, &m);
  EXPECT_EQ(ch.naming, "mixamo");
  EXPECT_EQ(names(s, ch.chain(Chain::kLeftLeg)),
            (Names{"mixamorig:LeftUpLeg",
                   "mixamorig:LeftLeg",
                   "mixamorig:LeftFoot",
                   "mixamorig:LeftToeBase"}));
  EXPECT_EQ(names(s, ch.chain(Chain::kRightArm)),
            (Names{"mixamorig:RightShoulder",
                   "mixamorig:RightArm",
                   "mixamorig:RightForeArm",
                   "mixamorig:RightHand"}));
  EXPECT_EQ(names(s, ch.chain(Chain::kSpine)),
            (Names{"mixamorig:Spine",
                   "mixamorig:Spine1",
                   "mixamorig:Spine2",
                   "mixamorig:Neck",
                   "mixamorig:Head"}));
  // 12 fingers, 2 toe ends and the head top are dropped, each with a reason.
  EXPECT_EQ(ch.dropped.size(), 15u);
  for (const DroppedJoint& d : ch.dropped) EXPECT_FALSE(d.reason.empty());
  const UnitsEstimate u = estimate_units(s, m, ch);
  EXPECT_EQ(u.unit, "cm");
}

TEST(Chains, SidesFromTheRestPoseWhenNamesSayNothing) {
  // Anonymous joint names: sides come from the rest pose (left = +X), with a warning.
  Skeleton s;
  int n = 0;
  auto add = [&](int parent, Eigen::Vector3d off) {
    Joint j;
    j.name = "j" + std::to_string(n++);
    j.parent = parent;
    j.offset = off;
    j.channels = {Channel::kZrotation, Channel::kXrotation, Channel::kYrotation};
    return s.add_joint(j);
  };
  const int pelvis = add(-1, {0, 1, 0});
  int a = add(pelvis, {0.1, 0, 0});  // left leg
  for (int k = 0; k < 3; ++k) a = add(a, {0, -0.3, 0});
  int b = add(pelvis, {-0.1, 0, 0});  // right leg
  for (int k = 0; k < 3; ++k) b = add(b, {0, -0.3, 0});
  int sp = add(pelvis, {0, 0.1, 0});
  sp = add(sp, {0, 0.2, 0});
  const int chest = sp;
  add(add(chest, {0, 0.2, 0}), {0, 0.1, 0});  // neck, head
  int l = add(chest, {0.1, 0.1, 0});
  for (int k = 0; k < 3; ++k) l = add(l, {0.2, 0, 0});
  int r = add(chest, {-0.1, 0.1, 0});
  for (int k = 0; k < 3; ++k) r = add(r, {-0.2, 0, 0});
  const ChainAssignment ch = assign_chains(s);
  EXPECT_EQ(ch.chain(Chain::kLeftLeg).front(), 1);
  EXPECT_EQ(ch.chain(Chain::kRightLeg).front(), 5);
  EXPECT_EQ(ch.chain(Chain::kSpine).size(), 4u);
  EXPECT_EQ(s.joint(ch.chain(Chain::kLeftArm).back()).name, s.joint(l).name);
  EXPECT_EQ(s.joint(ch.chain(Chain::kRightArm).back()).name, s.joint(r).name);
  EXPECT_FALSE(ch.warnings.empty());
}

TEST(Chains, RejectsSkeletonsWithoutPelvisOrArms) {
  Skeleton s;
  Joint root;
  root.name = "root";
  s.add_joint(root);
  Joint a;
  a.name = "a";
  a.parent = 0;
  s.add_joint(a);
  EXPECT_THROW(assign_chains(s), std::invalid_argument);
  Joint b = a, c = a;
  b.name = "b";
  c.name = "c";
  s.add_joint(b);
  s.add_joint(c);  // root has 3 leaf children: no arms
  EXPECT_THROW(assign_chains(s), std::invalid_argument);
}

TEST(Chains, NameMapsGiveCanonicalRoles) {
  EXPECT_EQ(canonical_role("cmu-3dsmax", "RightCollar"), "right_clavicle");
  EXPECT_EQ(canonical_role("cmu-3dsmax", "lowerneck"), "lower_neck");
  EXPECT_EQ(canonical_role("cmu-3dsmax", "RHipJoint"), "");
  EXPECT_EQ(canonical_role("cmu-hips", "RightUpLeg"), "right_hip");
  EXPECT_EQ(canonical_role("bandai", "LowerArm_R"), "right_elbow");
  EXPECT_EQ(canonical_role("mixamo", "mixamorig:LeftForeArm"), "left_elbow");
  EXPECT_FALSE(canonical_role("bandai", "Nope").has_value());
}

}  // namespace
}  // namespace locoid
