#include "synthetic/walker.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "reference/rotation/rotation.hpp"
#include "reference/skeleton/chains.hpp"

namespace locoid::synthetic {
namespace {

WalkTrial straight_trial(double noise_deg = 0) {
  WalkerParams p;
  p.path.segments = {LineSegment{8.0}};
  p.noise_deg = noise_deg;
  return make_walk_trial(p);
}

Eigen::VectorXd channel(const WalkTrial& t, const char* joint, int offset) {
  return t.motion.values.col(t.skeleton.first_channel(*t.skeleton.find(joint)) + offset);
}

double leg_phase_fraction(double phase, int foot) {  // foot 0 right, 1 left
  const double r = std::fmod(phase + (foot == 1 ? std::numbers::pi : 0.0), 2 * std::numbers::pi) /
                   (2 * std::numbers::pi);
  return r < 0 ? r + 1 : r;
}

TEST(Walker, PhaseAdvancesWithSpeedOverStepLength) {
  const WalkTrial t = straight_trial();
  // One cycle is two steps: omega = 2 pi v / (2 L).
  const double omega = 2 * std::numbers::pi * 1.3 / (2 * 0.7);
  for (int f = 0; f < t.motion.frames(); ++f)
    EXPECT_NEAR(t.phase[f], omega * f * t.motion.frame_time_s, 1e-12);
}

TEST(Walker, WalksAtTheRequestedSpeed) {
  // The hip amplitude is calibrated on a simulated straight walk to the step length, so the
  // pelvis covers 2 L per cycle. Measured over whole cycles (the bob and sway average out);
  // 1 % allows the one-frame rounding of the cycle boundaries (1/78 cycle at 60 fps).
  const WalkTrial t = straight_trial();
  const double cycle_frames = 2 * std::numbers::pi / (t.phase[1] - t.phase[0]);
  const int first = static_cast<int>(std::lround(cycle_frames));
  const int last = static_cast<int>(std::lround(4 * cycle_frames));
  const double speed = (t.motion.values(last, 0) - t.motion.values(first, 0)) /
                       ((last - first) * t.motion.frame_time_s);
  EXPECT_NEAR(speed, 1.3, 0.013);
}

TEST(Walker, JointAnglesHaveTheStatedAmplitudes) {
  const WalkTrial t = straight_trial();
  // Channels are Zrotation Xrotation Yrotation; flexion of the hip and dorsiflexion of the ankle
  // are negative X rotations, knee flexion a positive one (walker_gait.cpp).
  const Eigen::VectorXd hip = -channel(t, "right_hip", 1), knee = channel(t, "right_knee", 1),
                        ankle = -channel(t, "right_ankle", 1);
  EXPECT_GT(hip.maxCoeff(), 28);  // about +30 (+37 with the 0.7 m step's scaling)
  EXPECT_LT(hip.maxCoeff(), 40);
  EXPECT_GT(hip.minCoeff(), -25);
  EXPECT_LT(hip.minCoeff(), -12);
  EXPECT_GE(knee.minCoeff(), 0);  // the double-support IK never hyperextends the knee
  EXPECT_LT(knee.minCoeff(), 10);
  EXPECT_GT(knee.maxCoeff(), 58);
  EXPECT_LT(knee.maxCoeff(), 68);
  EXPECT_GT(ankle.minCoeff(), -20);
  EXPECT_LT(ankle.maxCoeff(), 20);
  EXPECT_GT(ankle.maxCoeff() - ankle.minCoeff(), 20);
  // Arm swing opposite to the leg: the right arm's forward swing (its shoulder's Y rotation)
  // is anti-correlated with the right hip's flexion.
  const Eigen::VectorXd arm = channel(t, "right_shoulder", 2);
  EXPECT_GT(arm.maxCoeff() - arm.minCoeff(), 20);
  EXPECT_LT(arm.maxCoeff() - arm.minCoeff(), 45);
  const Eigen::ArrayXd a = arm.array() - arm.mean(), h = hip.array() - hip.mean();
  EXPECT_LT((a * h).sum() / std::sqrt((a * a).sum() * (h * h).sum()), -0.7);
  // Small pelvis tilt/obliquity/rotation; the head faces the walking direction, upright.
  double pelvis_max = 0, head_max = 0;
  for (int f = 0; f < t.motion.frames(); ++f) {
    const Pose pose = forward_kinematics(t.skeleton, t.motion, f);
    const auto head = static_cast<std::size_t>(*t.skeleton.find("head"));
    pelvis_max =
        std::max(pelvis_max,
                 geodesic_angle(Eigen::Quaterniond::Identity(), remove_heading(pose.world_q[0])));
    head_max = std::max(
        head_max,
        geodesic_angle(Eigen::Quaterniond::Identity(), remove_heading(pose.world_q[head])));
  }
  EXPECT_GT(pelvis_max * 180 / std::numbers::pi, 2);
  EXPECT_LT(pelvis_max * 180 / std::numbers::pi, 10);
  EXPECT_LT(head_max * 180 / std::numbers::pi, 1e-6);  // exact stabilisation without noise
}

TEST(Walker, AnchoredToeKeepsItsGroundPosition) {
  // While a foot is the anchor (4 % .. 54 % of its cycle) its toe joint does not move on the
  // ground, to rounding (the channels go through Euler angles: ~1e-15 rad on ~1 m levers).
  const WalkTrial t = straight_trial(1.0);
  const int toes[2] = {*t.skeleton.find("right_toe"), *t.skeleton.find("left_toe")};
  int checked = 0;
  for (int f = 0; f + 1 < t.motion.frames(); ++f) {
    const Pose a = forward_kinematics(t.skeleton, t.motion, f);
    const Pose b = forward_kinematics(t.skeleton, t.motion, f + 1);
    for (int k = 0; k < 2; ++k) {
      const double p0 = leg_phase_fraction(t.phase[f], k),
                   p1 = leg_phase_fraction(t.phase[f + 1], k);
      if (p0 < 0.041 || p1 > 0.539 || p1 < p0) continue;
      const Eigen::Vector3d d = b.world_p[static_cast<std::size_t>(toes[k])] -
                                a.world_p[static_cast<std::size_t>(toes[k])];
      EXPECT_LT(std::hypot(d.x(), d.z()), 1e-9) << "frame " << f << " foot " << k;
      ++checked;
    }
  }
  EXPECT_GT(checked, t.motion.frames() / 2);
}

TEST(Walker, BobsAndSwaysAtStepFrequency) {
  const WalkTrial t = straight_trial();
  const int n = t.motion.frames();
  const Eigen::VectorXd height = t.motion.values.col(1), lateral = -t.motion.values.col(2);
  // Vertical bob of a few centimetres, lateral sway of a few centimetres each way.
  EXPECT_GT(height.maxCoeff() - height.minCoeff(), 0.02);
  EXPECT_LT(height.maxCoeff() - height.minCoeff(), 0.08);
  EXPECT_GT(lateral.maxCoeff() - lateral.minCoeff(), 0.02);
  EXPECT_LT(lateral.maxCoeff() - lateral.minCoeff(), 0.12);
  // The sway changes side every step (crosses its mean twice per cycle).
  const double steps = 2 * t.phase[n - 1] / (2 * std::numbers::pi);
  int crossings = 0;
  const double mean = lateral.mean();
  for (int f = 1; f < n; ++f)
    crossings += (lateral[f] - mean) * (lateral[f - 1] - mean) < 0 ? 1 : 0;
  EXPECT_NEAR(crossings, steps, 3);
  // The bob's lows come once per step, in double support (around each heel strike): every
  // frame in the lowest fifth of the range is within 8 % of a cycle after or 5 % before one.
  const double low = height.minCoeff() + 0.2 * (height.maxCoeff() - height.minCoeff());
  for (int f = 0; f < n; ++f) {
    if (height[f] > low) continue;
    const double in_step = std::fmod(leg_phase_fraction(t.phase[f], 0), 0.5);
    EXPECT_TRUE(in_step < 0.08 || in_step > 0.45) << "frame " << f << " at " << in_step;
  }
}

TEST(Walker, FollowsArcsAndBeziersToTheEnd) {
  WalkerParams p;
  p.path.start = {{1, -2}, 0.7};
  p.path.segments = {
      LineSegment{3.0},
      ArcSegment{2.0, std::numbers::pi / 2},
      BezierSegment{{Eigen::Vector2d(1, 0), Eigen::Vector2d(2, -1), Eigen::Vector2d(3, -1)}},
      ArcSegment{1.5, -std::numbers::pi / 3}};
  const WalkTrial t = make_walk_trial(p);
  const SampledPath path(p.path);
  // Pure pursuit 0.8 m ahead cuts arcs of radius R by about 0.8^2 / (2 R) = 0.16 m at R = 2,
  // and the sway adds +-4 cm: the pelvis stays within 0.25 m of the path.
  for (int f = 0; f < t.motion.frames(); f += 5) {
    const Eigen::Vector2d g(t.motion.values(f, 0), -t.motion.values(f, 2));
    double nearest = 1e9;
    for (double s = 0; s <= path.length_m(); s += 0.01)
      nearest = std::min(nearest, (path.at(s).position - g).norm());
    EXPECT_LT(nearest, 0.25) << "frame " << f;
  }
  const int last = t.motion.frames() - 1;
  const Eigen::Vector2d end(t.motion.values(last, 0), -t.motion.values(last, 2));
  EXPECT_LT((end - path.at(path.length_m()).position).norm(), 0.2);
}

TEST(Walker, ContactsFollowTheGaitCycle) {
  const WalkTrial t = straight_trial();
  // Over whole cycles each foot is in stance 60 % of the time (heel strike to toe-off).
  const int frames = static_cast<int>(4 * 2 * std::numbers::pi / (t.phase[1] - t.phase[0]));
  for (int k = 0; k < 2; ++k) {
    const auto& c = t.contact[static_cast<std::size_t>(k)];
    ASSERT_EQ(static_cast<int>(c.size()), t.motion.frames());
    ASSERT_LT(frames, t.motion.frames());
    const double stance = double(std::count(c.begin(), c.begin() + frames, true)) / frames;
    EXPECT_NEAR(stance, 0.6, 0.01);  // 1 % = one frame of the 4 x 78 at the boundaries
  }
}

TEST(Walker, IsDeterministicPerSeed) {
  WalkerParams p;
  p.path.segments = {LineSegment{3.0}};
  p.noise_deg = 1.0;
  const WalkTrial a = make_walk_trial(p), b = make_walk_trial(p);
  EXPECT_EQ(a.motion.values, b.motion.values);
  p.seed = 2;
  const WalkTrial c = make_walk_trial(p);
  EXPECT_GT((a.motion.values.topRows(50) - c.motion.values.topRows(50)).cwiseAbs().maxCoeff(), 0.1);
}

TEST(RandomWalkerParams, AreReproducibleAndVaried) {
  const auto a = random_walker_params(20, 3), b = random_walker_params(20, 3);
  ASSERT_EQ(a.size(), 20u);
  double min_speed = 9, max_speed = 0;
  bool arc = false, bezier = false;
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].speed_m_s, b[i].speed_m_s);
    EXPECT_EQ(a[i].seed, b[i].seed);
    EXPECT_GE(a[i].speed_m_s, 1.0);
    EXPECT_LT(a[i].speed_m_s, 1.6);
    EXPECT_GE(a[i].step_length_m, 0.54);
    EXPECT_LE(a[i].step_length_m, 0.86);
    EXPECT_GE(a[i].noise_deg, 0.3);
    EXPECT_LE(a[i].noise_deg, 1.0);
    min_speed = std::min(min_speed, a[i].speed_m_s);
    max_speed = std::max(max_speed, a[i].speed_m_s);
    for (const PathSegment& s : a[i].path.segments) {
      arc = arc || std::holds_alternative<ArcSegment>(s);
      bezier = bezier || std::holds_alternative<BezierSegment>(s);
    }
  }
  EXPECT_GT(max_speed - min_speed, 0.3);
  EXPECT_TRUE(arc);
  EXPECT_TRUE(bezier);
  EXPECT_THROW(random_walker_params(-1, 1), std::invalid_argument);
}

TEST(Walker, RejectsBadParametersNamingThem) {
  auto message = [](WalkerParams p) {
    if (p.path.segments.empty()) p.path.segments = {LineSegment{3.0}};
    try {
      make_walk_trial(p);
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  WalkerParams p;
  p.speed_m_s = 0;
  EXPECT_NE(message(p).find("speed_m_s"), std::string::npos);
  p = {};
  p.step_length_m = 2;
  EXPECT_NE(message(p).find("step_length_m"), std::string::npos);
  p = {};
  p.frame_time_s = 0;
  EXPECT_NE(message(p).find("frame_time_s"), std::string::npos);
  p = {};
  p.noise_deg = NAN;
  EXPECT_NE(message(p).find("noise_deg"), std::string::npos);
  p = {};
  p.path.segments = {LineSegment{0.5}};
  EXPECT_NE(message(p).find("path length"), std::string::npos);
  p = {};
  p.path.segments = {ArcSegment{-1, 1}};
  EXPECT_NE(message(p).find("arc radius"), std::string::npos);
}

}  // namespace
}  // namespace locoid::synthetic
