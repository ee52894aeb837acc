#include "reference/skeleton/skeleton.hpp"

#include <gtest/gtest.h>

#include <numbers>

namespace locoid {
namespace {

constexpr double kDeg = std::numbers::pi / 180;

Joint make(std::string name, int parent, Eigen::Vector3d offset, std::vector<Channel> ch) {
  Joint j;
  j.name = std::move(name);
  j.parent = parent;
  j.offset = offset;
  j.channels = std::move(ch);
  return j;
}

TEST(Skeleton, ForwardKinematicsOfAHandComputedArm) {
  using C = Channel;
  Skeleton s;
  s.add_joint(
      make("root", -1, {0, 0, 0}, {C::kXposition, C::kYposition, C::kZposition, C::kZrotation}));
  s.add_joint(make("upper", 0, {1, 0, 0}, {C::kZrotation}));
  Joint hand = make("hand", 1, {2, 0, 0}, {});
  hand.end_site = Eigen::Vector3d(0.5, 0, 0);
  s.add_joint(hand);
  ASSERT_EQ(s.channel_count(), 5);
  // root at (10, 0, 0) turned 90 deg about z; upper turned another 90 deg.
  Eigen::VectorXd frame(5);
  frame << 10, 0, 0, 90, 90;
  const Pose p = forward_kinematics(s, frame);
  EXPECT_LT((p.world_p[0] - Eigen::Vector3d(10, 0, 0)).norm(), 1e-12);
  EXPECT_LT((p.world_p[1] - Eigen::Vector3d(10, 1, 0)).norm(), 1e-12);
  EXPECT_LT((p.world_p[2] - Eigen::Vector3d(8, 1, 0)).norm(), 1e-12);
  EXPECT_LT((p.end_site_p[2] - Eigen::Vector3d(7.5, 1, 0)).norm(), 1e-12);
  EXPECT_TRUE(std::isnan(p.end_site_p[0].x()));
}

TEST(Skeleton, ChannelOrderIsTheMultiplicationOrder) {
  using C = Channel;
  Joint j = make("j", -1, {0, 0, 0}, {C::kZrotation, C::kXrotation, C::kYrotation});
  const double v[3] = {10, 20, 30};
  const Eigen::Matrix3d expected = (Eigen::AngleAxisd(10 * kDeg, Eigen::Vector3d::UnitZ()) *
                                    Eigen::AngleAxisd(20 * kDeg, Eigen::Vector3d::UnitX()) *
                                    Eigen::AngleAxisd(30 * kDeg, Eigen::Vector3d::UnitY()))
                                       .toRotationMatrix();
  EXPECT_LT((local_rotation(j, v) - expected).norm(), 1e-14);
  EXPECT_EQ(rotation_order(j), EulerOrder::kZXY);
}

TEST(Skeleton, PositionChannelsReplaceTheOffset) {
  using C = Channel;
  Joint j = make("j", -1, {1, 93, 2}, {C::kYposition, C::kZrotation});
  const double v[2] = {90, 0};
  EXPECT_EQ(local_translation(j, v), Eigen::Vector3d(1, 90, 2));
}

TEST(Skeleton, RejectsBadJoints) {
  using C = Channel;
  Skeleton s;
  EXPECT_THROW(s.add_joint(make("a", 0, {0, 0, 0}, {})), std::invalid_argument);
  s.add_joint(make("a", -1, {0, 0, 0}, {}));
  EXPECT_THROW(s.add_joint(make("a", 0, {0, 0, 0}, {})), std::invalid_argument);
  EXPECT_THROW(s.add_joint(make("b", 5, {0, 0, 0}, {})), std::invalid_argument);
  EXPECT_THROW(s.add_joint(make("b", -1, {0, 0, 0}, {})), std::invalid_argument);
  EXPECT_THROW(s.add_joint(make("b", 0, {0, 0, 0}, {C::kXrotation, C::kXrotation})),
               std::invalid_argument);
  EXPECT_THROW(s.add_joint(make("b", 0, {0, NAN, 0}, {})), std::invalid_argument);
  EXPECT_THROW(s.add_joint(make("", 0, {0, 0, 0}, {})), std::invalid_argument);
  EXPECT_THROW(forward_kinematics(s, Eigen::VectorXd(3)), std::invalid_argument);
}

TEST(Skeleton, ChannelNames) {
  EXPECT_EQ(parse_channel("Zrotation"), Channel::kZrotation);
  EXPECT_EQ(parse_channel("XPOSITION"), Channel::kXposition);
  EXPECT_FALSE(parse_channel("Wrotation").has_value());
  EXPECT_EQ(to_string(Channel::kYposition), "Yposition");
}

}  // namespace
}  // namespace locoid
