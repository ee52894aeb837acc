// Synthesis as `locoid walk` runs it (reference/locomotion/synthesize.hpp), on a model learned
// from procedural walks: along a path and behind a captured pelvis.
#include "reference/locomotion/synthesize.hpp"

#include <gtest/gtest.h>
#include <rapidcheck/gtest.h>

#include <numbers>
#include <stdexcept>

#include "reference/locomotion/learn.hpp"
#include "reference/locomotion/path_walk.hpp"
#include "reference/locomotion/pelvis_drive.hpp"
#include "tests/reference/locomotion/procedural_captures.hpp"

namespace locoid {
namespace {

const LocomotionModel& model() {
  static const LocomotionModel m = learn_locomotion(test::procedural_captures(6, 5), {});
  return m;
}

Path line(double length_m) {
  Path p;
  p.segments = {LineSegment{length_m}};
  return p;
}

TEST(SynthesizeAlongPath, OneFramePerPathPointOnTheSkeletonDeterministically) {
  const LocomotionModel& m = model();
  const Motion a = synthesize_along_path(m, line(6), {.speed_m_s = 1.2});
  const Motion b = synthesize_along_path(m, line(6), {.speed_m_s = 1.2});
  EXPECT_EQ(a.values, b.values);
  EXPECT_EQ(a.frames(), sample_path_walk(line(6), 1.2, m.frame_time_s, 1).frames());
  EXPECT_EQ(a.values.cols(), m.skeleton.channel_count());
  EXPECT_DOUBLE_EQ(a.frame_time_s, m.frame_time_s);
}

TEST(SynthesizeAlongPath, TheCleanupMovesOnlyTheLegs) {
  const LocomotionModel& m = model();
  const Motion raw = synthesize_along_path(m, line(6), {.foot_lock = false});
  const Motion locked = synthesize_along_path(m, line(6), {});
  ASSERT_EQ(raw.frames(), locked.frames());
  const int leg_first = m.skeleton.first_channel(m.chains.chain(Chain::kRightLeg).front());
  const int arm_first = m.skeleton.first_channel(m.chains.chain(Chain::kRightArm).front());
  EXPECT_GT((raw.values - locked.values).cwiseAbs().maxCoeff(), 0);
  EXPECT_EQ(raw.values.col(arm_first), locked.values.col(arm_first));
  EXPECT_NE(raw.values.col(leg_first), locked.values.col(leg_first));
}

TEST(SynthesizeAlongPath, RefusesABadSpeed) {
  EXPECT_THROW(synthesize_along_path(model(), line(6), {.speed_m_s = -1}), std::invalid_argument);
}

// A walk is causal: along a path P and along P continued by more segments, the walks agree in
// every frame but the last two strides of P's (the look-ahead of the foot-contact cleanup: a
// contact's lock point is the mean over the contact, a swing's lift waits for the next contact,
// and the blend reaches blend_s ahead). The cascade, the zig-zags and the warm-up look no
// further than the frame they make.
RC_GTEST_PROP(SynthesizeAlongPath, TheFirstFramesDoNotDependOnWhereThePathEnds, ()) {
  const LocomotionModel& m = model();
  Path p;
  const int segments = *rc::gen::inRange(1, 4);
  for (int i = 0; i < segments; ++i) {
    if (*rc::gen::arbitrary<bool>()) {
      p.segments.push_back(LineSegment{*rc::gen::inRange(15, 50) / 10.0});
    } else {
      // 1-100 degrees either way: an arc of 0 degrees is no arc (the path refuses it).
      const double degrees = *rc::gen::inRange(1, 101) * (*rc::gen::arbitrary<bool>() ? 1 : -1);
      const double angle = degrees * std::numbers::pi / 180.0;
      p.segments.push_back(ArcSegment{*rc::gen::inRange(20, 41) / 10.0, angle});
    }
  }
  Path longer = p;
  longer.segments.push_back(LineSegment{*rc::gen::inRange(10, 60) / 10.0});
  const double speed = *rc::gen::inRange(9, 15) / 10.0;
  Motion a, b;
  try {
    a = synthesize_along_path(m, p, {.speed_m_s = speed});
    b = synthesize_along_path(m, longer, {.speed_m_s = speed});
  } catch (const std::runtime_error& e) {
    RC_DISCARD(e.what());  // a walk the model refuses: nothing to compare
  }
  const Eigen::Index same = a.frames() - 2 * stride_frames(m);
  RC_PRE(same > 0);
  RC_ASSERT(b.frames() > a.frames());
  RC_ASSERT((a.values.topRows(same) - b.values.topRows(same)).cwiseAbs().maxCoeff() == 0.0);
}

TEST(SynthesizeFromPelvis, ReplaysACaptureOfTheTrainingWalker) {
  const LocomotionModel& m = model();
  const Capture held_out = test::procedural_captures(7, 5).back();
  const PelvisDrive drive = pelvis_drive(m, held_out);
  const Motion w = synthesize_from_pelvis(m, drive);
  EXPECT_EQ(w.frames(), drive.trajectory.frames());
  const Replay r = replay_capture(m, held_out);
  EXPECT_EQ(r.walk.frames(), r.truth.frames());
  EXPECT_EQ(r.signals.pelvis_position.cols(), r.truth.frames());
}

}  // namespace
}  // namespace locoid
