// The gait signals (reference/locomotion/gait_signals.hpp): the heading frame, the split of the
// pelvis path into X_bar and the zig-zags on paths with known parts, the PS inputs, the chains'
// checks, and extract_gait_signals -> compose_motion giving the motion back.
#include "reference/locomotion/gait_signals.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

#include "reference/locomotion/locomotion_model.hpp"
#include "reference/rotation/rotation.hpp"
#include "synthetic/walker.hpp"
#include "tests/reference/locomotion/walk_rates.hpp"

namespace locoid {
namespace {

using test::kCutoffHz;
using test::kFrameTime;
using test::kStepHz;

TEST(HeadingFrame, TurnsForwardOntoTheDirectionOfTravel) {
  for (double theta : {0.0, 0.4, std::numbers::pi / 2, -2.5, 7.0}) {
    const Eigen::Vector3d forward = heading_rotation(theta) * Eigen::Vector3d::UnitZ();
    EXPECT_LT((forward - Eigen::Vector3d(std::sin(theta), 0, std::cos(theta))).norm(), 1e-15);
    EXPECT_LT(
        (heading_rotation(theta) * Eigen::Vector3d::UnitY() - Eigen::Vector3d::UnitY()).norm(),
        1e-15);
    // world_R_pelvis = R_y(theta) exp(v); v = 0 is the heading itself.
    const Eigen::Vector3d v(0.1, -0.3, 0.2);
    EXPECT_LT(geodesic_angle(pelvis_world_rotation(theta, v).toRotationMatrix(),
                             heading_rotation(theta) * exp_map(v).toRotationMatrix()),
              1e-14);
    EXPECT_LT(
        geodesic_angle(pelvis_world_rotation(theta, Eigen::Vector3d::Zero()).toRotationMatrix(),
                       heading_rotation(theta)),
        1e-14);
  }
}

// A straight walk along heading theta at 1.2 m/s, pelvis at 0.9 m, with a lateral sway of 4 cm at
// the stride frequency and a bob of 2 cm at the step frequency (in the heading frame).
Eigen::Matrix3Xd swaying_walk(Eigen::Index frames, double theta) {
  Eigen::Matrix3Xd X(3, frames);
  for (Eigen::Index t = 0; t < frames; ++t) {
    const double s = kFrameTime * static_cast<double>(t);
    const Eigen::Vector3d local(0.04 * std::sin(2 * std::numbers::pi * 0.5 * kStepHz * s),
                                0.9 + 0.02 * std::cos(2 * std::numbers::pi * kStepHz * s),
                                1.2 * s);
    X.col(t) = heading_rotation(theta) * local;
  }
  return X;
}

TEST(SplitPelvisPath, SeparatesTheStraightPathFromItsZigZags) {
  constexpr Eigen::Index kFrames = 600;  // 20 s
  for (double theta : {0.0, std::numbers::pi / 2, -2.0}) {
    const Eigen::Matrix3Xd X = swaying_walk(kFrames, theta);
    const PathSplit split = split_pelvis_path(X, kCutoffHz, kFrameTime, "walk");
    ASSERT_EQ(split.heading_rad.size(), kFrames);
    // In the middle half (away from the end transients), the smooth path keeps under 0.4 % of the
    // sway (1 / (1 + 2^8), lowpass_test.cpp) and nothing of the bob: the heading is theta and
    // the zig-zags in the heading frame are the sway and bob as generated.
    double worst_heading = 0, worst_zigzag = 0;
    for (Eigen::Index t = kFrames / 4; t < 3 * kFrames / 4; ++t) {
      const double s = kFrameTime * static_cast<double>(t);
      const Eigen::Vector3d expected(0.04 * std::sin(2 * std::numbers::pi * 0.5 * kStepHz * s),
                                     0.02 * std::cos(2 * std::numbers::pi * kStepHz * s),
                                     0);
      worst_heading = std::max(worst_heading, std::abs(split.heading_rad(t) - theta));
      worst_zigzag = std::max(worst_zigzag, (split.zigzag_local.col(t) - expected).norm());
    }
    EXPECT_LT(worst_heading, 2e-3) << "theta " << theta;
    EXPECT_LT(worst_zigzag, 5e-4) << "theta " << theta;
    // X = X_bar + R_y(theta_t) zigzag_local at every frame, ends included.
    for (Eigen::Index t = 0; t < kFrames; ++t)
      EXPECT_LT((split.smooth.col(t) +
                 heading_rotation(split.heading_rad(t)) * split.zigzag_local.col(t) - X.col(t))
                    .norm(),
                1e-12);
  }
}

TEST(SplitPelvisPath, HeadingIsUnwrappedAroundCircles) {
  // One and a half turns counter-clockwise seen from above (+Y): the heading grows by 3 pi
  // without a 2 pi jump.
  constexpr double kRadius = 2.0, kSpeed = 1.2;
  constexpr Eigen::Index kFrames =
      static_cast<Eigen::Index>(3 * std::numbers::pi * kRadius / kSpeed / kFrameTime);
  Eigen::Matrix3Xd X(3, kFrames);
  for (Eigen::Index t = 0; t < kFrames; ++t) {
    const double a = kSpeed * kFrameTime * static_cast<double>(t) / kRadius;
    X.col(t) << kRadius * std::sin(a), 0.9, kRadius * std::cos(a);
  }
  const PathSplit split = split_pelvis_path(X, kCutoffHz, kFrameTime, "circle");
  const double step = kSpeed * kFrameTime / kRadius;
  // No 2 pi jump anywhere; in the middle (away from the odd reflection at the ends, which bends
  // the padded path the other way) the heading turns at the walk's rate.
  for (Eigen::Index t = 1; t < kFrames; ++t) {
    const double turn = split.heading_rad(t) - split.heading_rad(t - 1);
    EXPECT_LT(std::abs(turn), 3 * step) << t;
    if (t > kFrames / 4 && t < 3 * kFrames / 4) {
      EXPECT_NEAR(turn, step, 0.01 * step) << t;
    }
  }
  // atan2 alone would keep the heading in (-pi, pi].
  EXPECT_GT(split.heading_rad(kFrames - 1) - split.heading_rad(0), 2.5 * std::numbers::pi);
}

TEST(SplitPelvisPath, HeadingIsHeldWhileStanding) {
  // Standing for 2 s, then walking along theta: the standing frames keep the walk's heading.
  const double theta = 0.7;
  Eigen::Matrix3Xd X(3, 300);
  for (Eigen::Index t = 0; t < 300; ++t) {
    const double d = 1.2 * kFrameTime * static_cast<double>(std::max<Eigen::Index>(0, t - 60));
    X.col(t) << d * std::sin(theta), 0.9, d * std::cos(theta);
  }
  const PathSplit split = split_pelvis_path(X, kCutoffHz, kFrameTime, "standing start");
  for (Eigen::Index t = 0; t < 300; ++t) EXPECT_NEAR(split.heading_rad(t), theta, 1e-9) << t;
}

TEST(SplitPelvisPath, StandingStillIsNotAWalk) {
  const Eigen::Matrix3Xd X = Eigen::Vector3d(1, 0.9, 2).replicate(1, 100);
  try {
    split_pelvis_path(X, kCutoffHz, kFrameTime, "capture 7");
    ADD_FAILURE() << "no exception";
  } catch (const std::invalid_argument& e) {
    EXPECT_EQ(std::string(e.what()).rfind("capture 7: ", 0), 0u) << e.what();
  }
}

TEST(PelvisMotionInputs, VelocityInTheHeadingFrameAndHeight) {
  // Walking forward along theta at 1.2 m/s: (left 0, up 0, forward 1.2, height 0.9) everywhere
  // (central differences, one-sided at the ends, are exact on a line). Side-stepping to the
  // left (+x of the heading frame) gives the speed in the first row instead.
  for (double theta : {0.0, 1.0, -2.5}) {
    Eigen::Matrix3Xd forward(3, 20), sideways(3, 20);
    for (Eigen::Index t = 0; t < 20; ++t) {
      const double d = 1.2 * kFrameTime * static_cast<double>(t);
      forward.col(t) = heading_rotation(theta) * Eigen::Vector3d(0, 0.9, d);
      sideways.col(t) = heading_rotation(theta) * Eigen::Vector3d(d, 0.9, 0);
    }
    const Eigen::VectorXd heading = Eigen::VectorXd::Constant(20, theta);
    const Eigen::MatrixXd u = pelvis_motion_inputs(forward, heading, kFrameTime);
    const Eigen::MatrixXd w = pelvis_motion_inputs(sideways, heading, kFrameTime);
    ASSERT_EQ(u.rows(), 4);
    ASSERT_EQ(u.cols(), 20);
    for (Eigen::Index t = 0; t < 20; ++t) {
      EXPECT_LT((u.col(t) - Eigen::Vector4d(0, 0, 1.2, 0.9)).norm(), 1e-12) << t;
      EXPECT_LT((w.col(t) - Eigen::Vector4d(1.2, 0, 0, 0.9)).norm(), 1e-12) << t;
    }
  }
}

synthetic::WalkTrial procedural_trial() {
  synthetic::WalkerParams p = synthetic::random_walker_params(1, 5).front();
  p.frame_time_s = kFrameTime;
  return synthetic::make_walk_trial(p);
}

TEST(Chains, LowerNeckAndDrivableChecks) {
  const synthetic::WalkTrial trial = procedural_trial();
  const ChainAssignment chains = assign_chains(trial.skeleton, &trial.motion);
  const int neck = lower_neck_position(trial.skeleton, chains);
  EXPECT_EQ(
      trial.skeleton.joint(chains.chain(Chain::kSpine).at(static_cast<std::size_t>(neck))).name,
      "lower_neck");
  EXPECT_NO_THROW(check_drivable(trial.skeleton, chains, "walker"));
  // A chain joint with two rotation channels, a pelvis without Xposition: named errors.
  const int knee = chains.chain(Chain::kLeftLeg).at(1);
  Skeleton two_axes = trial.skeleton;
  two_axes.set_channels(knee, {Channel::kXrotation, Channel::kYrotation});
  EXPECT_THROW(check_drivable(two_axes, chains, "walker"), std::invalid_argument);
  try {
    check_drivable(two_axes, chains, "walker");
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find(trial.skeleton.joint(knee).name), std::string::npos)
        << e.what();
  }
  Skeleton no_x = trial.skeleton;
  no_x.set_channels(chains.pelvis,
                    {Channel::kYposition,
                     Channel::kZposition,
                     Channel::kZrotation,
                     Channel::kXrotation,
                     Channel::kYrotation});
  EXPECT_THROW(check_drivable(no_x, chains, "walker"), std::invalid_argument);
  ChainAssignment armless = chains;
  armless.chains[static_cast<std::size_t>(Chain::kRightArm)].clear();
  EXPECT_THROW(lower_neck_position(trial.skeleton, armless), std::invalid_argument);
}

TEST(GaitSignals, ComposeMotionGivesTheCaptureBack) {
  // Signals and back: every driven joint's local rotation and the pelvis position match the
  // capture (the Euler angles may sit on another branch; the rotations may not differ).
  const synthetic::WalkTrial trial = procedural_trial();
  const Skeleton& sk = trial.skeleton;
  const ChainAssignment chains = assign_chains(sk, &trial.motion);
  const GaitSignals g = extract_gait_signals(sk, chains, trial.motion, 1.0, kCutoffHz, "walker");
  const Eigen::Index N = trial.motion.frames();
  ASSERT_EQ(g.pelvis_position.cols(), N);
  ASSERT_EQ(g.pelvis_rotation.cols(), N);
  for (Chain c : kAllChains)
    ASSERT_EQ(g.chains[c].rows(), 3 * static_cast<Eigen::Index>(chains.chain(c).size()));
  const Motion back = compose_motion(sk,
                                     chains,
                                     trial.motion.values.row(0).transpose(),
                                     1.0,
                                     kFrameTime,
                                     g.pelvis_position,
                                     g.path.heading_rad,
                                     g.pelvis_rotation,
                                     g.chains);
  ASSERT_EQ(back.frames(), N);
  EXPECT_EQ(back.frame_time_s, kFrameTime);
  std::vector<int> driven = {chains.pelvis};
  for (Chain c : kAllChains)
    for (int j : chains.chain(c)) driven.push_back(j);
  double worst_angle = 0, worst_position = 0;
  for (Eigen::Index t = 0; t < N; ++t) {
    const auto a = local_rotations(sk, trial.motion.values.row(t).transpose());
    const auto b = local_rotations(sk, back.values.row(t).transpose());
    for (int j : driven)
      worst_angle =
          std::max(worst_angle,
                   geodesic_angle(a[static_cast<std::size_t>(j)], b[static_cast<std::size_t>(j)]));
    const Pose pa = forward_kinematics(sk, trial.motion, static_cast<int>(t));
    const Pose pb = forward_kinematics(sk, back, static_cast<int>(t));
    worst_position = std::max(worst_position,
                              (pa.world_p[static_cast<std::size_t>(chains.pelvis)] -
                               pb.world_p[static_cast<std::size_t>(chains.pelvis)])
                                  .norm());
  }
  EXPECT_LT(worst_angle, 1e-9);
  EXPECT_LT(worst_position, 1e-12);
}

TEST(GaitSignals, ExpMapReferenceMovesTheFirstFrameToTheNearestBranch) {
  // A reference 2 pi along the pelvis signal's first direction: the signal moves onto that shell
  // and stays continuous, the rotations unchanged.
  const synthetic::WalkTrial trial = procedural_trial();
  const ChainAssignment chains = assign_chains(trial.skeleton, &trial.motion);
  const GaitSignals g =
      extract_gait_signals(trial.skeleton, chains, trial.motion, 1.0, kCutoffHz, "walker");
  ExpMapReference reference;
  const Eigen::Vector3d v0 = g.pelvis_rotation.col(0);
  reference.pelvis = v0 + 2 * std::numbers::pi * v0.normalized();
  for (Chain c : kAllChains) reference.chains[c] = g.chains[c].col(0);
  const GaitSignals r = extract_gait_signals(
      trial.skeleton, chains, trial.motion, 1.0, kCutoffHz, "walker", &reference);
  EXPECT_GT(r.pelvis_rotation.col(0).norm(), std::numbers::pi);
  for (Eigen::Index t = 0; t < r.pelvis_rotation.cols(); ++t)
    EXPECT_LT(geodesic_angle(exp_map(Eigen::Vector3d(r.pelvis_rotation.col(t))),
                             exp_map(Eigen::Vector3d(g.pelvis_rotation.col(t)))),
              1e-12)
        << t;
  for (Chain c : kAllChains) EXPECT_LT((r.chains[c] - g.chains[c]).cwiseAbs().maxCoeff(), 1e-12);
}

}  // namespace
}  // namespace locoid
