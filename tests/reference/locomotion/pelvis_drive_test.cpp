// The paper's second mode on any skeleton (reference/locomotion/pelvis_drive.hpp).
#include "reference/locomotion/pelvis_drive.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <regex>
#include <stdexcept>
#include <string>
#include <vector>

#include "reference/io/bvh.hpp"
#include "reference/locomotion/learn.hpp"
#include "reference/locomotion/model_signals.hpp"
#include "reference/locomotion/synthesize.hpp"
#include "reference/skeleton/motion_ops.hpp"
#include "tests/data_dir.hpp"
#include "tests/reference/locomotion/bandai_captures.hpp"
#include "tests/reference/locomotion/procedural_captures.hpp"

namespace locoid {
namespace {

namespace fs = std::filesystem;

class PelvisDriveTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    captures_ = new std::vector<Capture>(test::procedural_captures(6, 7));
    model_ = new LocomotionModel(learn_locomotion(*captures_, {}));
  }
  static void TearDownTestSuite() {
    delete model_;
    delete captures_;
  }
  static std::vector<Capture>* captures_;
  static LocomotionModel* model_;
};
std::vector<Capture>* PelvisDriveTest::captures_ = nullptr;
LocomotionModel* PelvisDriveTest::model_ = nullptr;

TEST_F(PelvisDriveTest, ATrainingCaptureKeepsItsPathScaledToTheTrainingPelvisHeight) {
  const Capture& c = (*captures_)[2];
  const PelvisDrive d = pelvis_drive(*model_, c);
  const GaitSignals g = model_signals(*model_, c);
  ASSERT_EQ(d.trajectory.position.cols(), g.pelvis_position.cols());
  // 1e-12: one division and a mean of ~300 heights near 1 m.
  EXPECT_NEAR(d.scale, model_->pelvis_height_m / g.pelvis_position.row(1).mean(), 1e-12);
  EXPECT_NEAR(d.trajectory.position.row(1).mean(), model_->pelvis_height_m, 1e-12);
  // A uniform scale about the first ground point: the start stays, the heading is the same.
  EXPECT_NEAR(d.trajectory.position(0, 0), g.pelvis_position(0, 0), 1e-12);
  EXPECT_NEAR(d.trajectory.position(2, 0), g.pelvis_position(2, 0), 1e-12);
  EXPECT_NEAR((d.trajectory.heading_rad - g.path.heading_rad).cwiseAbs().maxCoeff(), 0.0, 1e-9);
}

TEST_F(PelvisDriveTest, AnotherSkeletonUnitAndFrameRateWalkTheSame) {
  // The capture in inches at 120 fps, under a static root joint (as Bandai's files have):
  // assign_chains finds the pelvis below the root, estimate_units the inch, and the resampling
  // back to the model's 30 fps lands on the original frames (every 4th). The drive and the walk
  // it gives are the same.
  const Capture& c = (*captures_)[2];
  Capture other{"other.bvh", Skeleton{}, c.motion};
  Joint root;
  root.name = "Reference";
  other.skeleton.add_joint(root);
  for (const Joint& j : c.skeleton.joints()) {
    Joint moved = j;
    moved.parent = j.parent + 1;  // -1 (the pelvis) becomes the new root, 0
    other.skeleton.add_joint(moved);
  }
  other.skeleton.scale(1 / 0.0254);
  scale_positions(other.skeleton, other.motion, 1 / 0.0254);
  other.motion = resample(other.skeleton, other.motion, c.motion.frame_time_s / 4);
  const PelvisDrive a = pelvis_drive(*model_, c);
  const PelvisDrive b = pelvis_drive(*model_, other);
  ASSERT_EQ(b.trajectory.position.cols(), a.trajectory.position.cols());
  EXPECT_NEAR(b.scale, a.scale, 1e-9);
  // 1e-9 m: the inch's 1/0.0254 and back, and the interpolation at the original sample times.
  EXPECT_NEAR((a.trajectory.position - b.trajectory.position).cwiseAbs().maxCoeff(), 0, 1e-9);
  const Motion wa = synthesize_from_pelvis(*model_, a);
  const Motion wb = synthesize_from_pelvis(*model_, b);
  ASSERT_EQ(wa.frames(), wb.frames());
  // 1e-6 deg: a linear cascade of stable models passes a 1e-9 m input difference on at ~1e-8.
  EXPECT_NEAR((wa.values - wb.values).cwiseAbs().maxCoeff(), 0, 1e-6);
}

TEST_F(PelvisDriveTest, RefusesAPelvisBelowTheFloor) {
  Capture c = (*captures_)[0];
  c.name = "under.bvh";
  const int y = c.skeleton.first_channel(0) + 1;  // the walker's pelvis: X, Y, Z position first
  c.motion.values.col(y).array() -= 10.0;
  try {
    pelvis_drive(*model_, c);
    FAIL() << "accepted a pelvis 10 m below the floor";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("under.bvh"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("above the floor"), std::string::npos) << e.what();
  }
}

TEST_F(PelvisDriveTest, ACmuCaptureIsReadAndItsCrouchRefusedWithItsCause) {
  // CMU 131_01 ("start, walk, stop", stylised): 31 joints, CMU units, 120 fps, against the
  // procedural walker's 23 joints in metres at 30 fps. It is read and scaled; at 2.5-3.5 s its
  // pelvis drops to 60 % of its standing height, a crouch no training walk has, and the model's
  // legs leave their range there (a Bandai model: the knee twisted 28 deg about its long axis):
  // refused, the capture named as the cause.
  const fs::path file = locoid::test::data_dir() / "mocap" / "cmu_subject131_bvh11" / "131_01.bvh";
  if (!fs::is_regular_file(file)) GTEST_SKIP() << "no CMU capture at " << file;
  io::BvhFile f = io::read_bvh(file);
  const Capture cmu{"131_01.bvh", std::move(f.skeleton), std::move(f.motion)};
  const PelvisDrive d = pelvis_drive(*model_, cmu);
  const double seconds = cmu.motion.frame_time_s * (cmu.motion.frames() - 1);
  EXPECT_NEAR(static_cast<double>(d.trajectory.position.cols() - 1) * model_->frame_time_s,
              seconds,
              model_->frame_time_s);
  // An adult's pelvis against the walker's: within a factor 1.5 either way.
  EXPECT_GT(d.scale, 1 / 1.5);
  EXPECT_LT(d.scale, 1.5);
  EXPECT_LT(d.trajectory.position.row(1).minCoeff(), 0.7 * model_->pelvis_height_m);  // the crouch
  try {
    synthesize_from_pelvis(*model_, d);
    FAIL() << "walked the crouch";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("the capture's pelvis drives the model outside"),
              std::string::npos)
        << e.what();
  }
}

TEST(PelvisDrive, TheCmuCapturesWalkingPartDrivesTheBandaiModel) {
  // The paper's second example: CMU 131_01 refused whole by a model of the 10 Bandai walks (in
  // the crouch, 1.9-3.8 s: the pelvis rotation left the range at 1.9 s while the turn response
  // was unbounded, the knee does at 3.0 s now that it is held to the training's,
  // turn_response_limit), its walking part after the crouch (`walk --pelvis-window 3.8 7`)
  // walked on the Bandai skeleton.
  const fs::path file = locoid::test::data_dir() / "mocap" / "cmu_subject131_bvh11" / "131_01.bvh";
  const std::vector<Capture> captures = test::bandai_captures();
  if (!fs::is_regular_file(file) || captures.empty()) GTEST_SKIP() << "no CMU or Bandai captures";
  io::BvhFile f = io::read_bvh(file);
  const Capture cmu{"131_01.bvh", std::move(f.skeleton), std::move(f.motion)};
  const LocomotionModel model = learn_locomotion(captures, {});
  try {
    synthesize_from_pelvis(model, pelvis_drive(model, cmu));
    FAIL() << "walked the whole of 131_01";
  } catch (const std::runtime_error& e) {
    // Named at the frame where it leaves the range, in seconds, with the window as the hint.
    const std::string message = e.what();
    std::smatch at;
    ASSERT_TRUE(std::regex_search(message, at, std::regex(R"(\(([0-9.]+) s\))"))) << message;
    EXPECT_GE(std::stod(at[1]), 1.9) << message;
    EXPECT_LE(std::stod(at[1]), 3.8) << message;
    EXPECT_NE(message.find("--pelvis-window"), std::string::npos) << message;
  }
  const Capture walking{cmu.name, cmu.skeleton, time_window(cmu.motion, 3.8, 7.0)};
  const PelvisDrive drive = pelvis_drive(model, walking);
  const Motion m = synthesize_from_pelvis(model, drive);
  EXPECT_NEAR(static_cast<double>(m.frames()) * model.frame_time_s, 3.2, 0.05);  // 3.2 s
  EXPECT_EQ(m.frames(), drive.trajectory.position.cols());
  EXPECT_EQ(m.values.cols(), model.skeleton.channel_count());
}

TEST(PelvisDrive, EveryHeldOutBandaiWalkIsWalkedFromItsFirstFrame) {
  // Learned on the other 9, walk 002's pelvis drives the model from frame 0. Warmed up on one
  // stride it was refused there: the zero state's transient left the right arm at 0.81 rad
  // against the training's 1.17-1.31 +- 0.35 (warmup_frames: two strides).
  std::vector<Capture> captures = test::bandai_captures();
  if (captures.empty()) GTEST_SKIP() << "no captures under " << test::bandai_dir();
  const auto held = std::find_if(captures.begin(), captures.end(), [](const Capture& c) {
    return c.name == "dataset-2_walk_normal_002.bvh";
  });
  ASSERT_NE(held, captures.end());
  const Capture walk_002 = *held;
  captures.erase(held);
  const LocomotionModel model = learn_locomotion(captures, {});
  const Motion m = synthesize_from_pelvis(model, pelvis_drive(model, walk_002));
  EXPECT_EQ(m.frames(), walk_002.motion.frames());
}

}  // namespace
}  // namespace locoid
