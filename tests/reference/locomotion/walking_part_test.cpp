// The walking part of a capture (reference/locomotion/walking_part.hpp): cut where the pelvis
// does not progress at a walker's pace, on pelvis paths with a known walk and on a learned model.
#include "reference/locomotion/walking_part.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>
#include <vector>

#include "reference/locomotion/learn.hpp"
#include "tests/reference/locomotion/procedural_captures.hpp"

namespace locoid {
namespace {

constexpr double kDt = 1.0 / 30.0;

/// A pelvis that stands for `stand_s` (swaying 3 cm sideways at 1 Hz, as a standing person
/// shifts weight), walks forward at speed_m_s for `walk_s`, and stands again for `after_s`.
Eigen::Matrix3Xd stand_walk_stand(double stand_s, double walk_s, double after_s, double speed_m_s) {
  const auto frames = static_cast<Eigen::Index>(std::lround((stand_s + walk_s + after_s) / kDt));
  Eigen::Matrix3Xd p(3, frames);
  for (Eigen::Index t = 0; t < frames; ++t) {
    const double time = static_cast<double>(t) * kDt;
    const double walked = std::clamp(time - stand_s, 0.0, walk_s) * speed_m_s;
    p.col(t) << 0.03 * std::sin(2 * std::numbers::pi * time), 0.9, walked;
  }
  return p;
}

/// A pelvis facing +Z at every frame of `p`.
Eigen::Matrix3Xd facing_z(const Eigen::Matrix3Xd& p) {
  return Eigen::Vector3d::UnitZ().replicate(1, p.cols());
}

TEST(WalkingPart, AWalkFromEndToEndIsKeptWhole) {
  const Eigen::Matrix3Xd p = stand_walk_stand(0, 6, 0, 1.0);
  const std::vector<FrameSpan> spans = walking_spans(p, facing_z(p), kDt);
  ASSERT_EQ(spans.size(), 1u);
  EXPECT_EQ(spans[0].first, 0);
  EXPECT_EQ(spans[0].count, p.cols());
}

TEST(WalkingPart, TheStandsBeforeAndAfterAreCut) {
  // At 1 m/s a frame walks once 0.2 s of the walk lies in its 1 s window: the span is the walk
  // and 0.3 s of each stand beside it (the window's half less 0.2 s), within a frame.
  const Eigen::Matrix3Xd p = stand_walk_stand(2, 4, 2, 1.0);
  const std::vector<FrameSpan> spans = walking_spans(p, facing_z(p), kDt);
  ASSERT_EQ(spans.size(), 1u);
  EXPECT_NEAR(spans[0].first * kDt, 2 - 0.3, 1.5 * kDt);
  EXPECT_NEAR((spans[0].first + spans[0].count) * kDt, 6 + 0.3, 1.5 * kDt);
}

/// `first` then `second`, the second moved on to where the first ends.
Eigen::Matrix3Xd joined(const Eigen::Matrix3Xd& first, const Eigen::Matrix3Xd& second) {
  Eigen::Matrix3Xd p(3, first.cols() + second.cols());
  const Eigen::Vector3d end(first(0, first.cols() - 1), 0, first(2, first.cols() - 1));
  p << first, (second.colwise() + end);
  return p;
}

TEST(WalkingPart, WalksOnEitherSideOfAStandAreTwoParts) {
  const Eigen::Matrix3Xd p = joined(stand_walk_stand(0, 3, 1, 1.0), stand_walk_stand(1, 3, 0, 1.2));
  const std::vector<FrameSpan> spans = walking_spans(p, facing_z(p), kDt);
  ASSERT_EQ(spans.size(), 2u);
  EXPECT_EQ(spans[0].first, 0);
  EXPECT_NEAR(spans[0].count * kDt, 3 + 0.3, 1.5 * kDt);
  // The second walk, from 0.5 - 0.2 / 1.2 s before it to its end.
  EXPECT_NEAR(spans[1].first * kDt, 5 - (0.5 - 0.2 / 1.2), 1.5 * kDt);
  EXPECT_EQ(spans[1].first + spans[1].count, p.cols());
}

TEST(WalkingPart, AWalkOfUnderTwoStridesIsLeftOutBesideALongerOne) {
  // 1 s of walking (1.6 s with the window's edges) before a stand, then 3 s.
  const Eigen::Matrix3Xd p = joined(stand_walk_stand(1, 1, 2, 1.0), stand_walk_stand(0, 3, 1, 1.2));
  const std::vector<FrameSpan> spans = walking_spans(p, facing_z(p), kDt);
  ASSERT_EQ(spans.size(), 1u);
  EXPECT_GT(spans[0].first * kDt, 3.0);
  // Alone, the short walk is the capture's part (learn's size check then judges its length).
  const std::vector<FrameSpan> alone =
      walking_spans(stand_walk_stand(1, 1, 1, 1.0), facing_z(stand_walk_stand(1, 1, 1, 1.0)), kDt);
  ASSERT_EQ(alone.size(), 1u);
  EXPECT_NEAR(alone[0].count * kDt, 1 + 2 * 0.3, 2 * kDt);
}

TEST(WalkingPart, WalkingBackwardsOrSidewaysIsNotAWalkingPart) {
  // 2 s backing away (+Z travel, facing -Z), then 4 s forwards; and a side step all along.
  const Eigen::Matrix3Xd p = joined(stand_walk_stand(0, 2, 0, 0.6), stand_walk_stand(0, 4, 0, 1.0));
  Eigen::Matrix3Xd facing = facing_z(p);
  const auto backing = static_cast<Eigen::Index>(std::lround(2 / kDt));
  facing.leftCols(backing) *= -1;
  const std::vector<FrameSpan> spans = walking_spans(p, facing, kDt);
  ASSERT_EQ(spans.size(), 1u);
  // The frames whose 1 s window holds more forward than backward travel, within two frames.
  EXPECT_NEAR(spans[0].first * kDt, 2.0, 0.5 + 2 * kDt);
  EXPECT_GE(spans[0].first * kDt, 1.5);
  EXPECT_EQ(spans[0].first + spans[0].count, p.cols());
  const Eigen::Matrix3Xd sideways = Eigen::Vector3d::UnitX().replicate(1, p.cols());
  EXPECT_TRUE(walking_spans(p, sideways, kDt).empty());
  // 50 deg off the travel (a walk leaning into a turn, or an awkward skeleton) still walks.
  const Eigen::Matrix3Xd turned =
      Eigen::Vector3d(
          std::sin(50 * std::numbers::pi / 180), 0, std::cos(50 * std::numbers::pi / 180))
          .replicate(1, p.cols());
  ASSERT_EQ(walking_spans(p, turned, kDt).size(), 1u);
}

TEST(WalkingPart, StandingIsRefusedWithItsBestProgress) {
  // A procedural walker's first pose held for 3 s.
  Capture standing = test::procedural_captures(1, 3).front();
  standing.name = "stand.bvh";
  standing.motion.values = standing.motion.values.row(0).replicate(90, 1).eval();
  const ChainAssignment chains = assign_chains(standing.skeleton, &standing.motion);
  const PreparedCapture c = pose_pelvis(standing, chains.pelvis);
  try {
    walking_parts(c, chains, 1.0, "learn: stand.bvh");
    FAIL() << "standing was taken for a walk";
  } catch (const std::invalid_argument& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("learn: stand.bvh: expected a walk"), std::string::npos) << what;
    EXPECT_NE(what.find("got at most 0.0"), std::string::npos) << what;
    EXPECT_NE(what.find("hint:"), std::string::npos) << what;
  }
}

TEST(WalkingPart, CropKeepsTheMotionAndThePelvisTogether) {
  const Capture c = test::procedural_captures(1, 3).front();
  const int pelvis = assign_chains(c.skeleton, &c.motion).pelvis;
  const PreparedCapture whole = pose_pelvis(c, pelvis);
  const PreparedCapture part = crop(crop(whole, {10, 50}), {5, 20});
  EXPECT_EQ(part.first_frame, 15);
  ASSERT_EQ(part.capture.motion.frames(), 20);
  ASSERT_EQ(part.pelvis_position.cols(), 20);
  ASSERT_EQ(part.pelvis_rotation.size(), 20u);
  EXPECT_EQ(part.capture.motion.values.row(0), c.motion.values.row(15));
  EXPECT_EQ(Eigen::Vector3d(part.pelvis_position.col(19)),
            Eigen::Vector3d(whole.pelvis_position.col(34)));
}

TEST(WalkingPart, LearnTrainsOnEachWalkingPartAndRecordsIt) {
  std::vector<Capture> captures = test::procedural_captures(4, 3);
  // The longest capture stands for 2 s in its first frame's pose before it walks, and for 2 s
  // halfway: two parts, each a trial of the capture's name.
  Capture& c =
      *std::max_element(captures.begin(), captures.end(), [](const auto& a, const auto& b) {
        return a.motion.frames() < b.motion.frames();
      });
  const Eigen::Index stand = 60, n = c.motion.values.rows(), half = n / 2;
  ASSERT_GE(half * kDt, kMinWalkingRunS + 1);
  Eigen::MatrixXd values(n + 2 * stand, c.motion.values.cols());
  values << c.motion.values.row(0).replicate(stand, 1), c.motion.values.topRows(half),
      c.motion.values.row(half).replicate(stand, 1), c.motion.values.bottomRows(n - half);
  c.motion.values = values;
  const std::string name = c.name;
  LearnOptions o;
  o.orders = {4, 4, 4, 4, 4, 4, 4};
  const LocomotionModel model = learn_locomotion(captures, o);
  std::vector<const TrainingTrial*> parts;
  for (const TrainingTrial& t : model.trials) {
    if (t.name == name) {
      parts.push_back(&t);
      continue;
    }
    EXPECT_EQ(t.first_frame, 0) << t.name;
    EXPECT_EQ(t.frames(), t.capture_frames) << t.name;
  }
  ASSERT_EQ(parts.size(), 2u);
  // The procedural walk is at speed from its first frame: each stand is cut to within half the
  // progress window of the walk beside it.
  for (const TrainingTrial* t : parts) EXPECT_EQ(t->capture_frames, n + 2 * stand);
  EXPECT_GE(parts[0]->first_frame, stand - 15);
  EXPECT_LE(parts[0]->first_frame, stand);
  EXPECT_GE(parts[0]->first_frame + parts[0]->frames(), stand + half);
  EXPECT_LE(parts[0]->first_frame + parts[0]->frames(), stand + half + 15);
  EXPECT_GE(parts[1]->first_frame, 2 * stand + half - 15);
  EXPECT_LE(parts[1]->first_frame, 2 * stand + half);
  EXPECT_EQ(parts[1]->first_frame + parts[1]->frames(), n + 2 * stand);
}

}  // namespace
}  // namespace locoid
