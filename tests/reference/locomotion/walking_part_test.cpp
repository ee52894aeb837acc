// The walking part of a capture (reference/locomotion/walking_part.hpp): cut where the pelvis
// does not progress at a walker's pace, on pelvis paths with a known walk and on a learned model.
#include "reference/locomotion/walking_part.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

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

TEST(WalkingPart, AWalkFromEndToEndIsKeptWhole) {
  const Eigen::Matrix3Xd p = stand_walk_stand(0, 6, 0, 1.0);
  const FrameSpan span = walking_span(p, kDt);
  EXPECT_EQ(span.first, 0);
  EXPECT_EQ(span.count, p.cols());
}

TEST(WalkingPart, TheStandsBeforeAndAfterAreCut) {
  // At 1 m/s a frame walks once 0.2 s of the walk lies in its 1 s window: the span is the walk
  // and 0.3 s of each stand beside it (the window's half less 0.2 s), within a frame.
  const Eigen::Matrix3Xd p = stand_walk_stand(2, 4, 2, 1.0);
  const FrameSpan span = walking_span(p, kDt);
  EXPECT_NEAR(span.first * kDt, 2 - 0.3, 1.5 * kDt);
  EXPECT_NEAR((span.first + span.count) * kDt, 6 + 0.3, 1.5 * kDt);
}

TEST(WalkingPart, TheLongerOfTwoWalksIsTheWalkingPart) {
  const Eigen::Matrix3Xd first = stand_walk_stand(1, 1.5, 2, 1.0);
  const Eigen::Matrix3Xd second = stand_walk_stand(0, 3, 1, 1.2);
  Eigen::Matrix3Xd p(3, first.cols() + second.cols());
  p << first, (second.colwise() + first.col(first.cols() - 1));
  const FrameSpan span = walking_span(p, kDt);
  // The second walk, from 0.5 - 0.2 / 1.2 s before it to as long after it.
  EXPECT_NEAR(span.first * kDt, first.cols() * kDt - (0.5 - 0.2 / 1.2), 2 * kDt);
  EXPECT_NEAR(span.count * kDt, 3 + 2 * 0.5 - 2 * 0.2 / 1.2, 2 * kDt);
}

TEST(WalkingPart, StandingIsRefusedWithItsBestProgress) {
  PreparedCapture c;
  c.capture.name = "stand.bvh";
  c.capture.motion.frame_time_s = kDt;
  c.pelvis_position = stand_walk_stand(3, 0, 0, 1.0) * 100;  // cm
  c.capture.motion.values = Eigen::MatrixXd::Zero(c.pelvis_position.cols(), 6);
  c.pelvis_rotation.assign(static_cast<std::size_t>(c.pelvis_position.cols()), {1, 0, 0, 0});
  try {
    walking_part(c, 0.01, "learn: stand.bvh");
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

TEST(WalkingPart, LearnTrainsOnTheWalkingPartAndRecordsIt) {
  std::vector<Capture> captures = test::procedural_captures(4, 3);
  // The first capture stands for 2 s in its first frame's pose before it walks.
  Capture& c = captures.front();
  const Eigen::Index stand = 60, n = c.motion.values.rows();
  Eigen::MatrixXd values(stand + n, c.motion.values.cols());
  values << c.motion.values.row(0).replicate(stand, 1), c.motion.values;
  c.motion.values = values;
  LearnOptions o;
  o.orders = {4, 4, 4, 4, 4, 4, 4};
  const LocomotionModel model = learn_locomotion(captures, o);
  const TrainingTrial& t = model.trials.front();
  EXPECT_EQ(t.capture_frames, stand + n);
  // The procedural walk is at speed from its first frame: the stand is cut to within half the
  // progress window of the walk.
  EXPECT_GE(t.first_frame, stand - 15);
  EXPECT_LE(t.first_frame, stand);
  EXPECT_EQ(t.first_frame + t.frames(), stand + n);
  for (std::size_t j = 1; j < model.trials.size(); ++j) {
    EXPECT_EQ(model.trials[j].first_frame, 0);
    EXPECT_EQ(model.trials[j].frames(), model.trials[j].capture_frames);
  }
}

}  // namespace
}  // namespace locoid
