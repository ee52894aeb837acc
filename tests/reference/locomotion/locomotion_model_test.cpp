// The locomotion model: exp-map signals of real captures, learn -> walk on procedural trials.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <string>
#include <vector>

#include "metrics/gait_metrics.hpp"
#include "metrics/motion_scores.hpp"
#include "reference/io/bvh.hpp"
#include "reference/locomotion/baselines.hpp"
#include "reference/locomotion/foot_lock.hpp"
#include "reference/locomotion/learn.hpp"
#include "reference/locomotion/synthesize.hpp"
#include "reference/skeleton/motion_ops.hpp"
#include "tests/data_dir.hpp"
#include "tests/reference/locomotion/bandai_captures.hpp"
#include "tests/reference/locomotion/procedural_captures.hpp"

namespace locoid {
namespace {

namespace fs = std::filesystem;

// A 2 pi jump of an exp-map is a step of about 6 rad; a human joint turns at most about
// 15 rad/s (0.5 rad per frame at 30 fps), so 1 rad per frame separates the two by a factor 6.
constexpr double kMaxExpMapStepRad = 1.0;

TEST(LocomotionSignals, RealCapturesGiveExpMapsWithoutJumps) {
  const std::vector<fs::path> files = test::bandai_walk_files();
  if (files.empty()) GTEST_SKIP() << "no Bandai captures under " << locoid::test::data_dir();
  for (const fs::path& file : files) {
    const io::BvhFile f = io::read_bvh(file);
    const ChainAssignment chains = assign_chains(f.skeleton, &f.motion);
    const double mpu = estimate_units(f.skeleton, f.motion, chains).meters_per_unit;
    const GaitSignals g =
        extract_gait_signals(f.skeleton, chains, f.motion, mpu, 0.45, file.string());
    double worst = 0;
    const auto scan = [&worst](const Eigen::MatrixXd& s) {
      for (Eigen::Index r = 0; r + 2 < s.rows() + 2; r += 3)
        for (Eigen::Index t = 1; t < s.cols(); ++t)
          worst = std::max(worst, (s.block<3, 1>(r, t) - s.block<3, 1>(r, t - 1)).norm());
    };
    scan(g.pelvis_rotation);
    for (const Eigen::MatrixXd& c : g.chains) scan(c);
    EXPECT_LT(worst, kMaxExpMapStepRad) << file;
  }
}

// The procedural gait is a deterministic function of the phase plus 0.3-1 deg of noise, and the
// pelvis carries the phase, so the cascade should explain most of the swing. Measured (seed 11,
// 8 training trials, one held out, 30 fps): 2.8 deg mean error against 6.3 deg for the mean pose.
// Bounds: half the mean pose's error (the model explains most of the pose variation) and 4 deg
// (the noise floor of about 1 deg, plus margin for other compilers' and BLAS's rounding).
constexpr double kProceduralBoundDeg = 4.0;

TEST(LocomotionLearn, RecoversTheProceduralGaitOnAHeldOutTrial) {
  std::vector<Capture> trials = test::procedural_captures(9, 11);
  const Capture held_out = trials.back();
  trials.pop_back();
  const LocomotionModel model = learn_locomotion(trials, {});
  const Replay replay = replay_capture(model, held_out);
  const GaitSignals& g = replay.signals;
  const Motion& truth = replay.truth;
  const Walk& walk = replay.walk;
  const metrics::JointAngleError e =
      metrics::joint_angle_error(model.skeleton, model.chains, truth, walk_motion(model, walk));
  const metrics::JointAngleError mean = metrics::joint_angle_error(
      model.skeleton,
      model.chains,
      truth,
      walk_motion(model, mean_pose_walk(model, g.pelvis_position, g.path.heading_rad)));
  EXPECT_LT(e.all.mean_deg, 0.5 * mean.all.mean_deg) << "mean pose " << mean.all.mean_deg;
  EXPECT_LT(e.all.mean_deg, kProceduralBoundDeg);
}

TEST(LocomotionLearn, CapturesAt120FpsGiveTheModelOf30Fps) {
  // learn resamples to kModelFrameTimeS. The 30 fps walks upsampled to 120 fps come back to
  // their own samples (every 4th frame), so the model and its walks are those of the 30 fps
  // captures: what the models see does not depend on the capture rate. (Learned at 120 fps
  // itself, --fps 0, the same walkers once gave a zig-zag model with rho 1.05; docs/locomotion.md
  // "Frame rate".)
  const std::vector<Capture> at30 = test::procedural_captures(6, 7);
  std::vector<Capture> at120 = at30;
  for (Capture& c : at120) c.motion = resample(c.skeleton, c.motion, 1.0 / 120.0);
  const LocomotionModel a = learn_locomotion(at30, {});
  const LocomotionModel b = learn_locomotion(at120, {});
  EXPECT_DOUBLE_EQ(b.frame_time_s, kModelFrameTimeS);
  const Walk raw_a = test::walk_line(a, 10, a.mean_speed_m_s).walk;
  const Walk raw_b = test::walk_line(b, 10, b.mean_speed_m_s).walk;
  const Motion wa = walk_motion(a, raw_a), wb = walk_motion(b, raw_b);
  ASSERT_EQ(wa.frames(), wb.frames());
  // 2 deg: the captures come back equal to 6e-13 deg, but learning amplifies rounding: the raw
  // walks were measured 0.13-0.62 deg apart at most (the same sensitivity that makes the
  // procedural 1.6 m/s walk pass in one build and fail in another, docs/suite.md).
  EXPECT_NEAR((wa.values - wb.values).cwiseAbs().maxCoeff(), 0.0, 2.0);
  // After the foot lock the walks are compared by their gait, not channel by channel: its
  // contacts are yes/no decisions, and one frame more or less of a contact moved a leg channel by
  // 19 degrees for that frame. The tolerances: a tenth of the suite's bounds (stance toe 10 cm/s,
  // still 25 %), one step per minute, a centimetre of step.
  const auto gait = [](const LocomotionModel& m, const Walk& w) {
    return metrics::gait_metrics(
        m.skeleton, m.chains, walk_motion(m, foot_lock(m, w)), m.meters_per_unit);
  };
  const metrics::GaitMetrics ga = gait(a, raw_a), gb = gait(b, raw_b);
  EXPECT_NEAR(ga.cadence_steps_min, gb.cadence_steps_min, 1.0);
  EXPECT_NEAR(ga.step_length_m, gb.step_length_m, 0.01);
  for (const auto& [fa, fb] : {std::pair{ga.right, gb.right}, std::pair{ga.left, gb.left}}) {
    EXPECT_NEAR(fa.stance_speed_median_cm_s, fb.stance_speed_median_cm_s, 1.0);
    EXPECT_NEAR(fa.still_fraction, fb.still_fraction, 0.025);
  }
}

TEST(LocomotionLearn, TheBandaiWalksAt60And120FpsWalkTheSameSeconds) {
  // The shared captures resampled to 60 and 120 fps (as a user's higher-rate captures would
  // come): each set learns at the defaults and walks a 10 m line in the same frames at the model's
  // 30 fps with the same gait. Tolerances as above: one step per minute, a centimetre of step, a
  // tenth of the suite's stance bounds.
  const std::vector<Capture> at30 = test::bandai_captures();
  if (at30.empty()) GTEST_SKIP() << "no captures under " << test::bandai_dir();
  const LocomotionModel a = learn_locomotion(at30, {});
  const Path line{{}, {LineSegment{10}}};
  const Motion wa = synthesize_along_path(a, line, {});
  const metrics::GaitMetrics ga =
      metrics::gait_metrics(a.skeleton, a.chains, wa, a.meters_per_unit);
  for (const double fps : {60.0, 120.0}) {
    std::vector<Capture> faster = at30;
    for (Capture& c : faster) c.motion = resample(c.skeleton, c.motion, 1.0 / fps);
    const LocomotionModel b = learn_locomotion(faster, {});
    const Motion wb = synthesize_along_path(b, line, {});
    EXPECT_EQ(wa.frames(), wb.frames()) << fps;
    // Bandai's files say 0.0333333 s, kept as it is (kFrameTimeToleranceS); resampled ones learn
    // at kModelFrameTimeS.
    EXPECT_NEAR(wb.frame_time_s, wa.frame_time_s, kFrameTimeToleranceS) << fps;
    const metrics::GaitMetrics gb =
        metrics::gait_metrics(b.skeleton, b.chains, wb, b.meters_per_unit);
    EXPECT_NEAR(ga.cadence_steps_min, gb.cadence_steps_min, 1.0) << fps;
    EXPECT_NEAR(ga.step_length_m, gb.step_length_m, 0.01) << fps;
    // 1.5 deg: a tenth of the generality bound (20 % of a 68 deg knee range).
    EXPECT_NEAR(ga.knee_range_deg, gb.knee_range_deg, 1.5) << fps;
    EXPECT_NEAR(metrics::worse_stance_speed_cm_s(ga), metrics::worse_stance_speed_cm_s(gb), 1.0)
        << fps;
    EXPECT_NEAR(metrics::worse_still_fraction(ga), metrics::worse_still_fraction(gb), 0.025) << fps;
  }
}

}  // namespace
}  // namespace locoid
