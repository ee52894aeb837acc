// The 11 real captures of the data folder's mocap/bandai_namco_dataset2 and cmu_subject131_bvh11
// (see ../shared/data/PROVENANCE.md; the other folders, more walks of other sets, are the
// generality cases' and the locomotion tests'): every one
// parses, maps onto the pelvis and five chains, survives read -> write -> read, and its forward
// kinematics matches an independent computation. Skipped when the data folder is absent.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <filesystem>
#include <numbers>

#include "reference/io/bvh.hpp"
#include "reference/skeleton/chains.hpp"
#include "reference/skeleton/motion_ops.hpp"
#include "tests/data_dir.hpp"

namespace locoid::io {
namespace {

std::vector<std::filesystem::path> captures() {
  std::vector<std::filesystem::path> files;
  for (const char* folder : {"bandai_namco_dataset2", "cmu_subject131_bvh11"}) {
    const std::filesystem::path dir = locoid::test::data_dir() / "mocap" / folder;
    if (!std::filesystem::is_directory(dir)) continue;
    for (const auto& e : std::filesystem::directory_iterator(dir))
      if (e.path().extension() == ".bvh") files.push_back(e.path());
  }
  std::sort(files.begin(), files.end());
  return files;
}

#define SKIP_WITHOUT_DATA()                                                   \
  if (captures().empty())                                                     \
  GTEST_SKIP() << "no BVH files under " << locoid::test::data_dir() / "mocap" \
               << " (scripts/fetch_data.sh, docs/data.md)"

// Independent forward kinematics: homogeneous transforms built from Eigen::AngleAxis, straight
// from the channel names, without locoid's local_rotation / forward_kinematics.
std::vector<Eigen::Vector3d> oracle_positions(const Skeleton& s, const Eigen::VectorXd& frame) {
  std::vector<Eigen::Affine3d> world(static_cast<std::size_t>(s.size()));
  std::vector<Eigen::Vector3d> p;
  int column = 0;
  for (int j = 0; j < s.size(); ++j) {
    const Joint& joint = s.joint(j);
    Eigen::Vector3d t = joint.offset;
    Eigen::Affine3d R = Eigen::Affine3d::Identity();
    for (Channel c : joint.channels) {
      const double v = frame[column++];
      const std::string_view name = to_string(c);
      const int axis = name[0] - 'X';
      if (name.substr(1) == "position") {
        t[axis] = v;
      } else {
        R = R * Eigen::AngleAxisd(v * std::numbers::pi / 180, Eigen::Vector3d::Unit(axis));
      }
    }
    const Eigen::Affine3d local = Eigen::Translation3d(t) * R;
    world[static_cast<std::size_t>(j)] =
        joint.parent < 0 ? local : world[static_cast<std::size_t>(joint.parent)] * local;
    p.push_back(world[static_cast<std::size_t>(j)].translation());
  }
  return p;
}

TEST(BvhData, ElevenFilesParseAndMapOntoFiveChains) {
  SKIP_WITHOUT_DATA();
  const auto files = captures();
  EXPECT_EQ(files.size(), 11u);
  for (const auto& path : files) {
    SCOPED_TRACE(path.string());
    const BvhFile f = read_bvh(path);
    const ChainAssignment ch = assign_chains(f.skeleton, &f.motion);
    EXPECT_EQ(f.skeleton.joint(ch.pelvis).name, "Hips");
    for (Chain c : {Chain::kRightLeg, Chain::kLeftLeg, Chain::kRightArm, Chain::kLeftArm})
      EXPECT_EQ(ch.chain(c).size(), 4u) << to_string(c);
    std::size_t in_chains = 1;
    for (Chain c : kAllChains) in_chains += ch.chain(c).size();
    EXPECT_EQ(in_chains + ch.dropped.size(), static_cast<std::size_t>(f.skeleton.size()));
    EXPECT_TRUE(ch.warnings.empty());
    const UnitsEstimate u = estimate_units(f.skeleton, f.motion, ch);
    EXPECT_GT(u.hip_height * u.meters_per_unit, 0.75);
    EXPECT_LT(u.hip_height * u.meters_per_unit, 1.05);
    if (path.filename() == "131_01.bvh") {
      EXPECT_EQ(f.skeleton.size(), 31);
      EXPECT_EQ(f.motion.frames(), 994);
      EXPECT_EQ(ch.naming, "cmu-3dsmax");
      EXPECT_EQ(ch.chain(Chain::kSpine).size(), 6u);  // 23 joints kept
      EXPECT_EQ(ch.dropped.size(), 8u);
      EXPECT_EQ(u.unit, "cmu");
      EXPECT_EQ(f.skeleton.joint(*f.skeleton.find("LeftShoulder")).channels[1],
                Channel::kXrotation);  // mixed orders: arms ZXY
      EXPECT_EQ(rotation_order(f.skeleton.joint(*f.skeleton.find("LeftHip"))), EulerOrder::kZYX);
    } else {
      EXPECT_EQ(f.skeleton.size(), 22);
      EXPECT_EQ(f.motion.frame_time_s, 0.0333333);
      EXPECT_EQ(ch.naming, "bandai");
      EXPECT_EQ(ch.chain(Chain::kSpine).size(), 4u);
      ASSERT_EQ(ch.dropped.size(), 1u);
      EXPECT_EQ(f.skeleton.joint(ch.dropped[0].joint).name, "joint_Root");
      EXPECT_EQ(u.unit, "cm");
    }
  }
}

TEST(BvhData, ForwardKinematicsMatchesAnIndependentComputation) {
  SKIP_WITHOUT_DATA();
  for (const auto& path : captures()) {
    SCOPED_TRACE(path.string());
    const BvhFile f = read_bvh(path);
    for (int frame : {0, f.motion.frames() / 2, f.motion.frames() - 1}) {
      const Pose pose = forward_kinematics(f.skeleton, f.motion, frame);
      const auto expected = oracle_positions(f.skeleton, f.motion.values.row(frame).transpose());
      for (int j = 0; j < f.skeleton.size(); ++j)
        ASSERT_LT(
            (pose.world_p[static_cast<std::size_t>(j)] - expected[static_cast<std::size_t>(j)])
                .norm(),
            1e-9)
            << f.skeleton.joint(j).name << " frame " << frame;
    }
  }
}

double max_world_difference(const BvhFile& a, const BvhFile& b) {
  double d = 0;
  for (int frame = 0; frame < a.motion.frames(); ++frame) {
    const Pose pa = forward_kinematics(a.skeleton, a.motion, frame);
    const Pose pb = forward_kinematics(b.skeleton, b.motion, frame);
    for (std::size_t j = 0; j < pa.world_p.size(); ++j)
      d = std::max(d, (pa.world_p[j] - pb.world_p[j]).norm());
  }
  return d;
}

TEST(BvhData, ReadWriteReadKeepsWorldPositions) {
  SKIP_WITHOUT_DATA();
  for (const auto& path : captures()) {
    SCOPED_TRACE(path.string());
    const BvhFile f = read_bvh(path);
    const ChainAssignment ch = assign_chains(f.skeleton, &f.motion);
    const double hip = estimate_units(f.skeleton, f.motion, ch).hip_height;
    // Shortest exact text: bit-exact.
    const BvhFile exact = parse_bvh(to_bvh_string(f.skeleton, f.motion), "rewritten");
    EXPECT_EQ(exact.motion.values, f.motion.values);
    EXPECT_EQ(max_world_difference(f, exact), 0.0);
    // Six decimals: world positions within 1e-6 of the hip height.
    const BvhFile six = parse_bvh(to_bvh_string(f.skeleton, f.motion, {.precision = 6}), "six");
    EXPECT_LT(max_world_difference(f, six), 1e-6 * hip);
  }
}

TEST(BvhData, ResamplingTheCmuCaptureTo30FpsHitsEveryFourthFrame) {
  SKIP_WITHOUT_DATA();
  const auto files = captures();
  const auto it = std::find_if(
      files.begin(), files.end(), [](const auto& p) { return p.filename() == "131_01.bvh"; });
  if (it == files.end()) GTEST_SKIP() << "131_01.bvh not found";
  const BvhFile f = read_bvh(*it);
  // 120 fps file (Frame Time .0083333): resample to four times its frame time.
  const Motion m = resample(f.skeleton, f.motion, 4 * f.motion.frame_time_s);
  EXPECT_EQ(m.frames(), (f.motion.frames() - 1) / 4 + 1);
  for (int k = 0; k < m.frames(); k += 7) {
    const Pose a = forward_kinematics(f.skeleton, f.motion, 4 * k);
    const Pose b = forward_kinematics(f.skeleton, m, k);
    for (std::size_t j = 0; j < a.world_p.size(); ++j)
      ASSERT_LT((a.world_p[j] - b.world_p[j]).norm(), 1e-9) << k;
  }
  // Back up to 120 fps: the original frames are hit again.
  const Motion up = resample(f.skeleton, m, f.motion.frame_time_s);
  const Pose a = forward_kinematics(f.skeleton, f.motion, 400);
  const Pose b = forward_kinematics(f.skeleton, up, 400);
  EXPECT_LT((a.world_p[0] - b.world_p[0]).norm(), 1e-9);
}

TEST(BvhData, ConvertingRotationOrderKeepsWorldPositions) {
  SKIP_WITHOUT_DATA();
  BvhFile f = read_bvh(captures().front());
  const BvhFile original = f;
  set_rotation_order(f.skeleton, f.motion, EulerOrder::kXYZ);
  const ChainAssignment ch = assign_chains(original.skeleton, &original.motion);
  const double hip = estimate_units(original.skeleton, original.motion, ch).hip_height;
  EXPECT_LT(max_world_difference(original, f), 1e-9 * hip);
}

}  // namespace
}  // namespace locoid::io
