// Walking beyond the training speeds (reference/locomotion/speed_law.hpp).
#include "reference/locomotion/speed_law.hpp"

#include <gtest/gtest.h>

#include <stdexcept>
#include <string>
#include <vector>

#include "reference/locomotion/learn.hpp"
#include "reference/locomotion/synthesize.hpp"
#include "tests/reference/locomotion/procedural_captures.hpp"

namespace locoid {
namespace {

const LocomotionModel& six_walk_model() {
  static const LocomotionModel m = learn_locomotion(test::procedural_captures(6, 5), {});
  return m;
}

Path straight_line(double length_m) { return {{}, {LineSegment{length_m}}}; }

TEST(SpeedLaw, TheRangeIsTheTrainingTrialsAndThePlanClampsToIt) {
  const LocomotionModel& m = six_walk_model();
  const SpeedRange r = training_speed_range(m);
  EXPECT_LT(r.min_m_s, m.mean_speed_m_s);
  EXPECT_GT(r.max_m_s, m.mean_speed_m_s);
  const SpeedPlan inside = plan_speed(m, m.mean_speed_m_s);
  EXPECT_EQ(inside.cascade_speed_m_s, m.mean_speed_m_s);
  EXPECT_EQ(inside.time_scale, 1);
  const SpeedPlan fast = plan_speed(m, 2 * r.max_m_s);
  EXPECT_EQ(fast.cascade_speed_m_s, r.max_m_s);
  EXPECT_DOUBLE_EQ(fast.time_scale, 0.5);
  const SpeedPlan slow = plan_speed(m, 0.5 * r.min_m_s);
  EXPECT_EQ(slow.cascade_speed_m_s, r.min_m_s);
  EXPECT_DOUBLE_EQ(slow.time_scale, 2);
  EXPECT_THROW(plan_speed(m, 0), std::invalid_argument);
  EXPECT_THROW(plan_speed(m, std::nan("")), std::invalid_argument);
}

TEST(SpeedLaw, PlayingAtSpeedScalesTheDurationAndKeepsTheFrameTime) {
  const LocomotionModel& m = six_walk_model();
  const Motion walk = synthesize_along_path(m, straight_line(6), {});
  const Motion fast = play_at_speed(m, walk, {.cascade_speed_m_s = 1, .time_scale = 0.5});
  EXPECT_DOUBLE_EQ(fast.frame_time_s, m.frame_time_s);
  // Half the duration: (N - 1) / 2 frame times, rounded down by the resampling.
  EXPECT_EQ(fast.frames(), (walk.frames() - 1) / 2 + 1);
  // The first frame is the walk's (1e-9 degrees: the rounding of resample's Euler round trip).
  EXPECT_LT((fast.values.row(0) - walk.values.row(0)).cwiseAbs().maxCoeff(), 1e-9);
  EXPECT_EQ(play_at_speed(m, walk, {.cascade_speed_m_s = 1, .time_scale = 1}).values, walk.values);
}

TEST(SpeedLaw, AWalkWalksAndAFrozenOrHoppingPoseDoesNot) {
  const LocomotionModel& m = six_walk_model();
  const Motion walk = synthesize_along_path(m, straight_line(8), {});
  EXPECT_TRUE(is_walking(m, walk, m.mean_speed_m_s));
  // The first pose gliding along the walk's pelvis path: the feet slide, never in contact.
  Motion frozen = walk;
  const int root = m.skeleton.first_channel(m.chains.pelvis);
  for (Eigen::Index f = 1; f < frozen.values.rows(); ++f) {
    const Eigen::RowVectorXd first = walk.values.row(0);
    for (Eigen::Index c = 0; c < first.size(); ++c)
      if (c < root || c >= root + 3) frozen.values(f, c) = first(c);
  }
  EXPECT_FALSE(is_walking(m, frozen, m.mean_speed_m_s));
  // The whole body lifted 15 cm over the middle second: neither foot down.
  Motion hop = walk;
  const Eigen::Index mid = hop.values.rows() / 2, up = root + 1;
  hop.values.col(up).segment(mid, 30).array() += 0.15 / m.meters_per_unit;
  EXPECT_FALSE(is_walking(m, hop, m.mean_speed_m_s));
}

TEST(SynthesizeAlongPath, BeyondTheTrainingSpeedsTheWalkStillWalks) {
  // Twice the fastest training speed, made by the cascade at that speed or by the walk at the
  // fastest one played twice as fast (whichever is_walking accepts): it walks, in the asked time.
  const LocomotionModel& m = six_walk_model();
  const double speed = 2 * training_speed_range(m).max_m_s;
  SpeedChoice chosen;
  const Motion w = synthesize_along_path(m, straight_line(10), {.speed_m_s = speed}, &chosen);
  EXPECT_NEAR(static_cast<double>(w.frames() - 1) * w.frame_time_s, 10 / speed, 0.5);
  EXPECT_TRUE(is_walking(m, w, speed));
  // The user is told: the asked speed, the training range, how the walk was made.
  EXPECT_NE(chosen.walked, SpeedWalked::kWithinTraining);
  const std::string note = describe_speed(m, speed, chosen);
  EXPECT_NE(note.find("beyond the training speeds"), std::string::npos) << note;
  EXPECT_EQ(note.find('\n'), std::string::npos) << note;
  SpeedChoice within{{}, SpeedWalked::kWarped};
  synthesize_along_path(m, straight_line(4), {.speed_m_s = m.mean_speed_m_s}, &within);
  EXPECT_EQ(within.walked, SpeedWalked::kWithinTraining);
  EXPECT_EQ(describe_speed(m, m.mean_speed_m_s, within), "");
}

TEST(SpeedLaw, AWalkThatDoesNotWalkIsMadeFromOneThatDoes) {
  // choose_speed with a probe that says which speed walks: the asked speed where it walks;
  // beyond the range the edge's walk played faster or slower; within it the mean's where the
  // asked one does not walk, else the asked one (nothing walks better).
  const LocomotionModel& m = six_walk_model();
  const SpeedRange range = training_speed_range(m);
  const double mean = m.mean_speed_m_s, slow = 0.5 * range.min_m_s;
  const double inside = 0.5 * (range.min_m_s + mean);
  std::vector<double> asked;
  const auto walks_at = [&asked](double walking) {
    return [&asked, walking](double v) {
      asked.push_back(v);
      return v == walking;
    };
  };
  SpeedChoice c = choose_speed(m, inside, walks_at(inside));
  EXPECT_EQ(c.walked, SpeedWalked::kWithinTraining);
  EXPECT_EQ(c.plan.time_scale, 1);
  c = choose_speed(m, inside, walks_at(mean));
  EXPECT_EQ(c.walked, SpeedWalked::kWarpedWithin);
  EXPECT_EQ(c.plan.cascade_speed_m_s, mean);
  EXPECT_DOUBLE_EQ(c.plan.time_scale, mean / inside);
  const std::string note = describe_speed(m, inside, c);
  EXPECT_NE(note.find("within the training speeds"), std::string::npos) << note;
  EXPECT_NE(note.find("does not walk"), std::string::npos) << note;
  asked.clear();
  c = choose_speed(m, inside, walks_at(-1));  // nothing walks
  EXPECT_EQ(c.walked, SpeedWalked::kWithinTraining);
  EXPECT_EQ(c.plan.cascade_speed_m_s, inside);
  EXPECT_EQ(asked.size(), 2u);
  c = choose_speed(m, slow, walks_at(-1));
  EXPECT_EQ(c.walked, SpeedWalked::kWarped);
  EXPECT_EQ(c.plan.cascade_speed_m_s, range.min_m_s);
  const std::string below = describe_speed(m, slow, c);
  EXPECT_NE(below.find("below the training speeds"), std::string::npos) << below;
  EXPECT_NE(below.find("played 0.5x as fast"), std::string::npos) << below;
}

}  // namespace
}  // namespace locoid
