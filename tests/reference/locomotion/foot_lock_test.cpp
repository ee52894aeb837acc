// The foot-contact cleanup (reference/locomotion/foot_lock.hpp).
#include "reference/locomotion/foot_lock.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "metrics/gait_metrics.hpp"
#include "metrics/motion_scores.hpp"
#include "reference/locomotion/learn.hpp"
#include "reference/locomotion/path_walk.hpp"
#include "reference/locomotion/synthesize.hpp"
#include "reference/locomotion/walk_check.hpp"
#include "tests/reference/locomotion/bandai_captures.hpp"
#include "tests/reference/locomotion/procedural_captures.hpp"

namespace locoid {
namespace {

TEST(FootLock, PlantsTheFeetOfAWalkAlongAPath) {
  // Learned on procedural trials, a 12 m line: raw, the stance feet slide; locked, they are
  // still and step x cadence carries the speed, and no toe goes more than 1 cm below the
  // training floor (measured 0.62 cm, in the first frame only, where the raw toe is 1.65 cm
  // under it with the leg straight: the lock raises it as far as the blend into the first
  // contact allows).
  const LocomotionModel model = learn_locomotion(test::procedural_captures(8, 5), {});
  const Walk raw = test::walk_line(model, 12, 1.3).walk;
  metrics::GaitParams params;
  params.floor_m = model.floor_m;
  const auto measure = [&](const Walk& w) {
    return metrics::gait_metrics(model.skeleton, model.chains, walk_motion(model, w), 1.0, params);
  };
  const metrics::GaitMetrics before = measure(raw), after = measure(foot_lock(model, raw));
  for (const metrics::FootGait* f : {&after.right, &after.left}) {
    EXPECT_LE(f->stance_speed_median_cm_s, 10);
    EXPECT_GE(f->still_fraction, 0.25);
    EXPECT_LE(f->penetration_cm, 1.0);
  }
  EXPECT_NEAR(after.step_speed_ratio, 1, 0.15);
  EXPECT_GT(before.right.stance_speed_median_cm_s, 2 * after.right.stance_speed_median_cm_s + 5);
}

TEST(FootLock, LiftsASwingToeOffTheFloorWithoutAFlightPhase) {
  // The procedural model at 0.8 m/s swings its toes low: the captures' swing profile lifts the
  // frames a swing toe spends within 5 cm of the floor (the metric's stance: those frames moving
  // at swing speed raise its stance toe median), without adding a frame with no foot down (the
  // lift waits for the other foot's contact) and without lifting the swing's peak past the
  // captures' (the raw peak is kept where it clears 10 cm).
  const LocomotionModel model = learn_locomotion(test::procedural_captures(8, 5), {});
  const Walk raw = test::walk_line(model, 12, 0.8).walk;
  metrics::GaitParams params;
  params.floor_m = model.floor_m;
  const auto measure = [&](double lift) {
    LocomotionModel tuned = model;
    tuned.tuning.foot_lock.swing_lift = lift;
    return metrics::gait_metrics(
        model.skeleton, model.chains, walk_motion(model, foot_lock(tuned, raw)), 1.0, params);
  };
  const metrics::GaitMetrics unlifted = measure(0), lifted = measure(1);
  for (const auto& [before, after] :
       {std::pair{&unlifted.right, &lifted.right}, std::pair{&unlifted.left, &lifted.left}}) {
    EXPECT_LT(after->stance_fraction, before->stance_fraction);
    EXPECT_LE(after->swing_clearance_cm,
              std::max(before->swing_clearance_cm, 100 * model.swing_height_m.maxCoeff()) + 0.5);
  }
  EXPECT_LE(lifted.airborne_fraction, unlifted.airborne_fraction + 1e-12);
}

TEST(CheckWalk, RefusesWhatDiverges) {
  // A good walk passes; NaN, a pelvis 1 m off the path, a joint far out of the training range
  // each fail with one line naming what.
  const LocomotionModel model = learn_locomotion(test::procedural_captures(6, 7), {});
  const auto [p, good] = test::walk_line(model, 6, 1.3);
  EXPECT_NO_THROW(check_walk(model, training_ranges(model), good, &p.position));
  EXPECT_NO_THROW(check_walk(model, training_ranges(model), foot_lock(model, good), &p.position));
  const auto* path = &p.position;  // a structured binding cannot be captured before clang 16
  const auto fails = [&](Walk w, const std::string& what) {
    try {
      check_walk(model, training_ranges(model), w, path);
      ADD_FAILURE() << "accepted " << what;
    } catch (const std::runtime_error& e) {
      EXPECT_NE(std::string(e.what()).find(what), std::string::npos) << e.what();
      EXPECT_EQ(std::string(e.what()).find('\n'), std::string::npos);
    }
  };
  Walk nan = good;
  nan.chains[Chain::kSpine](4, 20) = std::nan("");
  fails(nan, "NaN");
  Walk off = good;
  off.pelvis_position.row(0).array() += 1.0;
  fails(off, "from the path");
  Walk wild = good;
  wild.chains[Chain::kRightLeg](3, 30) += 3.0;
  fails(wild, "right_leg exp-map component 3, frame 30");
}

TEST(FootLock, KeepsTheJointAnglesOfAReplayedCapture) {
  // Leave-one-out on the Bandai walks (learn on 9, replay the 10th through the model): the lock
  // moves the joint-angle error by less than 0.75 degrees (suite/cases/locomotion.cpp, the
  // locomotion/bandai case's bound and why; measured on walk 008: 3.61 raw, 4.13
  // locked; 4.09 when the swing was lifted to a fixed 10 cm peak and the stance toe held at its
  // raw height: the captures' swing profile and stance height cost 0.04 degrees here and took
  // the active walks' stance toes from 32 to 7 cm/s).
  std::vector<Capture> captures = test::bandai_captures();
  if (captures.empty()) GTEST_SKIP() << "no captures under " << test::bandai_dir();
  const Capture held_out = captures.back();  // walk 008
  captures.pop_back();
  const LocomotionModel model = learn_locomotion(captures, {});
  const Replay r = replay_capture(model, held_out);
  const double raw =
      metrics::joint_angle_error(model.skeleton, model.chains, r.truth, walk_motion(model, r.walk))
          .all.mean_deg;
  const double locked =
      metrics::joint_angle_error(
          model.skeleton, model.chains, r.truth, walk_motion(model, foot_lock(model, r.walk)))
          .all.mean_deg;
  EXPECT_LT(std::abs(locked - raw), 0.75) << raw << " -> " << locked;
}

TEST(FootLock, PlantsTheOuterFootOfAHeldOutTurn) {
  // Learned on the other 9 Bandai walks, the right turn replayed: the raw model's outer (left)
  // stance toe slides forward on the floor at about the walking speed while the right foot
  // swings, too fast for the contact rules; that no walk has a flight phase plants it (measured
  // foot-locked stance toe medians right / left: without the rule 22 / 82 cm/s, with it 0 / 13;
  // the captures' own are 3-8). The bounds leave room over the measured figures: 5 and 25
  // against 0 and 13, and 50 under 82 for the slide without the rule.
  std::vector<Capture> captures = test::bandai_captures();
  if (captures.empty()) GTEST_SKIP() << "no captures under " << test::bandai_dir();
  const Capture turn = captures[1];  // walk-turn-right 001
  captures.erase(captures.begin() + 1);
  const LocomotionModel model = learn_locomotion(captures, {});
  const Walk raw = replay_capture(model, turn).walk;
  metrics::GaitParams params;
  params.floor_m = model.floor_m;
  const auto measure = [&](const FootLockTuning& o) {
    LocomotionModel tuned = model;
    tuned.tuning.foot_lock = o;
    return metrics::gait_metrics(model.skeleton,
                                 model.chains,
                                 walk_motion(model, foot_lock(tuned, raw)),
                                 model.meters_per_unit,
                                 params);
  };
  FootLockTuning no_support;
  no_support.support_swing_speed_fraction = 1e9;  // no foot swings this fast ...
  no_support.support_speed_fraction = 0;          // ... or stands this still: the rule is off
  const metrics::GaitMetrics with = measure({}), without = measure(no_support);
  EXPECT_LE(with.right.stance_speed_median_cm_s, 5);
  EXPECT_LE(with.left.stance_speed_median_cm_s, 25);
  EXPECT_GT(without.left.stance_speed_median_cm_s, 50);
}

}  // namespace
}  // namespace locoid
