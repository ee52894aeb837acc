#include "metrics/gait_metrics.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "reference/io/bvh.hpp"
#include "synthetic/walker.hpp"
#include "tests/data_dir.hpp"

namespace locoid::metrics {
namespace {

using synthetic::make_walk_trial;
using synthetic::WalkerParams;
using synthetic::WalkTrial;

// What a walk must satisfy (DESIGN.md 2.7; the thresholds of issue 12's synthesis cases).
void expect_walks(const GaitMetrics& m, const std::string& what) {
  for (const FootGait* f : {&m.right, &m.left}) {
    EXPECT_LE(f->stance_speed_median_cm_s, 10) << what;
    EXPECT_GE(f->still_fraction, 0.25) << what;
    EXPECT_LE(f->penetration_cm, 2) << what;
  }
  EXPECT_NEAR(m.step_speed_ratio, 1, 0.15) << what;
  EXPECT_GE(m.knee_range_deg, 40) << what;
  EXPECT_GE(m.knee_trend, 0.85) << what;
  EXPECT_LE(m.start.knee_max_deg, 80) << what;
  EXPECT_LE(m.end.knee_max_deg, 80) << what;
  EXPECT_LE(m.start.toe_height_max_cm, 20) << what;
  EXPECT_LE(m.end.toe_height_max_cm, 20) << what;
  // Alternating feet, each foot off the floor while the other stands (the generality cases'
  // bounds, suite/cases/generality.cpp).
  EXPECT_LE(std::abs(m.right.swings - m.left.swings), 1) << what;
  EXPECT_GE(m.right.swings, m.steps / 2 - 1) << what;
  EXPECT_LE(m.airborne_fraction, 0.02) << what;
  EXPECT_GE(swing_clearance_cm(m), 6) << what;
}

struct Walk {
  WalkTrial trial;
  ChainAssignment chains;
  explicit Walk(const WalkerParams& p)
      : trial(make_walk_trial(p)), chains(assign_chains(trial.skeleton)) {}
  GaitMetrics metrics(const GaitParams& params = {}) const {
    return gait_metrics(trial.skeleton, chains, trial.motion, 1.0, params);
  }
  int channel(const std::string& joint, int k) const {
    for (int j = 0; j < trial.skeleton.size(); ++j)
      if (trial.skeleton.joint(j).name == joint) return trial.skeleton.first_channel(j) + k;
    ADD_FAILURE() << "no joint " << joint;
    return 0;
  }
};

WalkerParams line(double length_m, double speed_m_s = 1.3, double step_m = 0.7) {
  WalkerParams p;
  p.speed_m_s = speed_m_s;
  p.step_length_m = step_m;
  p.frame_time_s = 1.0 / 30;
  p.path.segments = {LineSegment{length_m}};
  return p;
}

TEST(GaitMetrics, ProceduralWalkWalks) {
  // The walker's ground truth plants its feet and steps 0.7 m at 1.3 m/s: 111 steps/min.
  const Walk w(line(20));
  const GaitMetrics m = w.metrics();
  expect_walks(m, "procedural 20 m line");
  EXPECT_NEAR(m.speed_m_s, 1.3, 0.05);
  EXPECT_NEAR(m.step_length_m, 0.7, 0.05);
  EXPECT_NEAR(m.cadence_steps_min, 60 * 1.3 / 0.7, 3);
  EXPECT_LT(m.right.stance_speed_median_cm_s, 1);
  EXPECT_EQ(m.turning_frames, 0);
  EXPECT_TRUE(std::isnan(m.pelvis_into_turn_deg));
}

TEST(GaitMetrics, SwingClearanceAndFramesWithNoFootDown) {
  // The walker always has a foot down and swings each foot once per stride.
  const Walk w(line(20));
  const GaitMetrics m = w.metrics();
  EXPECT_EQ(m.airborne_fraction, 0);
  for (const FootGait* f : {&m.right, &m.left}) {
    EXPECT_NEAR(f->swings, m.steps / 2.0, 2);
    EXPECT_GT(f->swing_clearance_cm, 2);
    EXPECT_LT(f->swing_clearance_cm, 30);
  }
  // Lifted 20 cm above the floor it stood on: no foot is down in any frame, and every swing
  // peaks 20 cm higher.
  Walk lifted(line(20));
  lifted.trial.motion.values.col(1).array() += 0.2;
  GaitParams on_floor;
  on_floor.floor_m = 0.5 * (m.right.floor_m + m.left.floor_m);
  const GaitMetrics up = lifted.metrics(on_floor);
  EXPECT_EQ(up.airborne_fraction, 1);
  const GaitMetrics same_floor = w.metrics(on_floor);
  EXPECT_NEAR(up.left.swing_clearance_cm, same_floor.left.swing_clearance_cm + 20, 1e-6);
  EXPECT_EQ(up.left.swings, same_floor.left.swings);
}

TEST(GaitMetrics, CadenceAndStepLengthFollowTheWalk) {
  // Same speed, shorter steps: higher cadence, step x cadence still the speed.
  const GaitMetrics a = Walk(line(15, 1.2, 0.75)).metrics();
  const GaitMetrics b = Walk(line(15, 1.2, 0.55)).metrics();
  EXPECT_NEAR(a.step_length_m, 0.75, 0.05);
  EXPECT_NEAR(b.step_length_m, 0.55, 0.05);
  EXPECT_NEAR(b.cadence_steps_min / a.cadence_steps_min, 0.75 / 0.55, 0.08);
  EXPECT_NEAR(a.step_speed_ratio, 1, 0.05);
  // The walker's swing toe overshoots its landing point a little at short steps (measured
  // 1.10 at 0.55 m, 1.00 at 0.75 m): within the 15 % a walk is allowed.
  EXPECT_NEAR(b.step_speed_ratio, 1, 0.15);
}

TEST(GaitMetrics, SlidingFeetFail) {
  // The root carried 60 % further than the feet step: every stance foot slides at 0.8 m/s.
  Walk w(line(15));
  w.trial.motion.values.col(0) *= 1.6;
  w.trial.motion.values.col(2) *= 1.6;
  const GaitMetrics m = w.metrics();
  EXPECT_GT(m.right.stance_speed_median_cm_s, 40);
  EXPECT_GT(m.left.stance_speed_median_cm_s, 40);
  EXPECT_LT(m.right.still_fraction, 0.1);
  EXPECT_LT(m.step_speed_ratio, 0.7);
  // A foot that never stops has one long swing, not one per stride.
  EXPECT_LE(m.right.swings, 2);
  EXPECT_LE(m.left.swings, 2);
}

TEST(GaitMetrics, OneSlidingFootMakesUnequalSwings) {
  // The left hip wobbles +-10 degrees at 2.4 Hz: the left toe never stays still through a
  // stance (it starts and stops five times a second), while the right foot plants and lifts as
  // before.
  Walk w(line(15));
  const GaitMetrics before = w.metrics();
  const int hip = w.channel("left_hip", 1);
  Eigen::MatrixXd& v = w.trial.motion.values;
  for (Eigen::Index f = 0; f < v.rows(); ++f)
    v(f, hip) += 10.0 * std::sin(0.5 * static_cast<double>(f));
  const GaitMetrics m = w.metrics();
  EXPECT_EQ(before.right.swings, m.right.swings);
  EXPECT_GT(std::abs(m.right.swings - m.left.swings), 1);
}

TEST(GaitMetrics, AHopIsAirborne) {
  // The whole body 12 cm up for one second in the middle of the walk: neither foot is on the
  // floor (every frame of the hop).
  Walk w(line(10));
  const GaitMetrics before = w.metrics();
  const GaitParams given{.floor_m = before.right.floor_m};
  Eigen::MatrixXd& v = w.trial.motion.values;
  v.col(1).segment(60, 30).array() += 0.12;
  const GaitMetrics m = w.metrics(given);
  EXPECT_GE(m.airborne_fraction, 30.0 / static_cast<double>(v.rows()));
  EXPECT_LT(before.airborne_fraction, 0.02);
}

TEST(GaitMetrics, FrozenPoseFails) {
  // Every frame the first frame's pose, the root gliding along the line: no steps, no knee
  // motion, feet never still.
  Walk w(line(10));
  Eigen::MatrixXd& v = w.trial.motion.values;
  for (Eigen::Index f = 1; f < v.rows(); ++f)
    v.row(f).tail(v.cols() - 3) = v.row(0).tail(v.cols() - 3);
  const GaitMetrics m = w.metrics();
  EXPECT_EQ(m.steps, 0);
  EXPECT_TRUE(std::isnan(m.cadence_steps_min));
  EXPECT_LT(m.knee_range_deg, 1);
  EXPECT_LT(m.right.still_fraction, 0.05);
  EXPECT_GT(m.right.stance_speed_median_cm_s, 100);
}

TEST(GaitMetrics, DyingGaitFails) {
  // The joint rotations fade linearly to the first frame's pose over a 30 s walk: the knee
  // range of the last 10 s is a fraction of the first 10 s's.
  Walk w(line(39));
  Eigen::MatrixXd& v = w.trial.motion.values;
  const Eigen::Index n = v.rows(), c = v.cols() - 6;
  for (Eigen::Index f = 0; f < n; ++f) {
    const double keep = 1 - 0.9 * static_cast<double>(f) / static_cast<double>(n - 1);
    v.row(f).tail(c) = v.row(0).tail(c) + keep * (v.row(f).tail(c) - v.row(0).tail(c));
  }
  const GaitMetrics m = w.metrics();
  EXPECT_GT(m.duration_s, 29);
  EXPECT_LT(m.knee_trend, 0.5);
  EXPECT_GT(m.knee_range_first_deg, 40);
}

TEST(GaitMetrics, KickAtTheStartFails) {
  // The first 10 frames bend the right knee by 110 degrees: the foot flies up behind.
  Walk w(line(10));
  const int knee = w.channel("right_knee", 1);  // ZXY: the X rotation, the flexion axis
  w.trial.motion.values.col(knee).head(10).array() = 110;
  const GaitMetrics m = w.metrics();
  EXPECT_GT(m.start.knee_max_deg, 100);
  EXPECT_GT(m.start.toe_height_max_cm, 30);
  EXPECT_LT(m.end.knee_max_deg, 80);
}

TEST(GaitMetrics, PenetrationBelowAGivenFloor) {
  // The whole walk 7 cm lower than the floor its feet stand on.
  Walk w(line(10));
  GaitParams given;
  given.floor_m = w.metrics().right.floor_m;
  w.trial.motion.values.col(1).array() -= 0.07;
  const GaitMetrics m = w.metrics(given);
  EXPECT_NEAR(m.right.penetration_cm, 7, 0.5);
  EXPECT_NEAR(m.left.penetration_cm, 7, 0.5);
  EXPECT_LT(w.metrics().right.penetration_cm, 0.5);  // against its own floor it stands on it
}

TEST(GaitMetrics, RejectsBadInput) {
  Walk w(line(5));
  EXPECT_THROW(gait_metrics(w.trial.skeleton, w.chains, w.trial.motion, 0.0),
               std::invalid_argument);
  Motion two = w.trial.motion;
  two.values.conservativeResize(2, Eigen::NoChange);
  EXPECT_THROW(gait_metrics(w.trial.skeleton, w.chains, two, 1.0), std::invalid_argument);
  Motion bad = w.trial.motion;
  bad.values(3, 4) = std::nan("");
  EXPECT_THROW(gait_metrics(w.trial.skeleton, w.chains, bad, 1.0), std::invalid_argument);
}

TEST(GaitMetrics, RealCapturesWalk) {
  // The Bandai walks (one actor, 30 fps) pass every threshold; the turns turn into the curve.
  // Measured (docs/locomotion_data.md): stance toe 3-8 cm/s, still 41-47 %, step x cadence
  // 0.98-1.06 of the speed, knee range 67-69 deg; turns: pelvis 4.8 / 9.8 deg into the turn,
  // lean 1.9 / 3.4 deg.
  const std::filesystem::path dir = locoid::test::data_dir() / "mocap/bandai_namco_dataset2";
  if (!std::filesystem::exists(dir)) GTEST_SKIP() << "no captures under " << dir;
  int files = 0;
  for (const auto& e : std::filesystem::directory_iterator(dir)) {
    if (e.path().extension() != ".bvh") continue;
    ++files;
    const io::BvhFile b = io::read_bvh(e.path());
    const ChainAssignment chains = assign_chains(b.skeleton, &b.motion);
    const double mpu = estimate_units(b.skeleton, b.motion, chains).meters_per_unit;
    const GaitMetrics m = gait_metrics(b.skeleton, chains, b.motion, mpu);
    const std::string name = e.path().filename().string();
    expect_walks(m, name);
    EXPECT_NEAR(m.cadence_steps_min, 108, 6) << name;
    // Measured 9.7-10.4 cm (gait_metrics_tool), one foot down in every frame.
    EXPECT_NEAR(m.left.swing_clearance_cm, 10, 1) << name;
    EXPECT_NEAR(m.right.swing_clearance_cm, 10, 1) << name;
    EXPECT_EQ(m.airborne_fraction, 0) << name;
    if (name.find("turn") != std::string::npos) {
      EXPECT_GT(m.turning_frames, 30) << name;
      EXPECT_GE(m.pelvis_into_turn_deg, 1.5) << name;
      EXPECT_GE(m.trunk_lean_deg, 0.75) << name;
    }
  }
  EXPECT_EQ(files, 10);
}

TEST(GaitSummary, NamesEachFigureOnceAndTakesTheWorseFoot) {
  GaitMetrics g;
  g.right = {.stance_speed_median_cm_s = 4, .still_fraction = 0.4, .penetration_cm = 0.5};
  g.left = {.stance_speed_median_cm_s = 12, .still_fraction = 0.2, .penetration_cm = 0.1};
  g.cadence_steps_min = 108;
  const auto summary = gait_summary(g);
  std::map<std::string, double> by_name(summary.begin(), summary.end());
  EXPECT_EQ(by_name.size(), summary.size());
  EXPECT_EQ(by_name.at("stance_speed_median_cm_s"), 12);
  EXPECT_EQ(by_name.at("still_fraction"), 0.2);
  EXPECT_EQ(by_name.at("penetration_cm"), 0.5);
  EXPECT_EQ(by_name.at("cadence_steps_min"), 108);
}

}  // namespace
}  // namespace locoid::metrics
