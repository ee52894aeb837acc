// Synthesis (reference/locomotion/synthesize.hpp, cascade.hpp, initial_states.hpp) on a hand-made
// model with a closed-form cascade output (tiny_model.hpp): the wiring PS -> S1, S2, S3 -> lower
// neck -> S4, S5, the operating points, the warm-up, the zig-zags added back, initial states,
// determinism, shapes, errors.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <stdexcept>

#include "reference/locomotion/cascade.hpp"
#include "reference/locomotion/gait_signals.hpp"
#include "reference/locomotion/initial_states.hpp"
#include "reference/locomotion/synthesize.hpp"
#include "tests/reference/locomotion/tiny_model.hpp"

namespace locoid {
namespace {

using test::kTinyChainJoints;
using test::kTinyChainPole;
using test::kTinyFrameTime;
using test::kTinyPsPole;

constexpr double kTol = 1e-12;
constexpr double kSpeed = 1.3, kHeight = 0.95;
const double kTheta = std::numbers::pi / 2;  // walking along world +X

// Initial states with a distinct value per sub-model (zig-zag: amplitude 0.04, phase 0).
InitialStates some_states() {
  InitialStates x0;
  x0.x0[0] = Eigen::Vector2d(0.04, 0);
  for (std::size_t k = 1; k < kSubModelCount; ++k)
    x0.x0[k] = Eigen::VectorXd::Constant(1, 0.1 * static_cast<double>(k));
  return x0;
}

// The closed-form cascade for a straight walk at kSpeed, `height`, from x0, `shift` frames after
// the start of the states (the warm-up runs the cascade that many frames earlier).
struct Expected {
  Eigen::Matrix3Xd pelvis_rotation;
  ChainSignals chains;
};
Expected closed_form(const InitialStates& x0,
                     Eigen::Index frames,
                     double height,
                     Eigen::Index shift = 0) {
  Expected e;
  e.pelvis_rotation.resize(3, frames);
  for (std::size_t c = 0; c < 5; ++c)
    e.chains[kAllChains[c]].resize(3 * kTinyChainJoints[c], frames);
  for (Eigen::Index t = 0; t < frames; ++t) {
    const double k = static_cast<double>(t + shift);
    const double a_t = std::pow(kTinyPsPole, k);
    const double x =
        a_t * x0.x0[1](0) + (kSpeed - test::kTinySpeedMean) * (1 - a_t) / (1 - kTinyPsPole);
    e.pelvis_rotation.col(t) << x + 0.01, 0.02, 0.1 * (height - test::kTinyHeightMean) + 0.03;
    for (std::size_t c = 0; c < 3; ++c) {
      const double s = std::pow(kTinyChainPole, k) * x0.x0[2 + c](0);
      for (Eigen::Index r = 0; r < e.chains[kAllChains[c]].rows(); ++r)
        e.chains[kAllChains[c]](r, t) =
            0.5 * s +
            (0.1 * static_cast<double>(r + 1) + 0.01 * static_cast<double>(c)) *
                e.pelvis_rotation(0, t) +
            0.001 * static_cast<double>(r);
    }
    const Eigen::Vector3d neck = e.chains[Chain::kSpine].block<3, 1>(3 * test::kTinyLowerNeck, t);
    for (std::size_t c = 3; c < 5; ++c) {
      const double s = std::pow(kTinyChainPole, k) * x0.x0[2 + c](0);
      e.chains[kAllChains[c]].col(t) << (neck.array() + 0.5 * s), (2 * neck.array() + 0.5 * s);
    }
  }
  return e;
}

void expect_walk_is(const Walk& w, const Expected& e) {
  EXPECT_LT((w.pelvis_rotation - e.pelvis_rotation).cwiseAbs().maxCoeff(), kTol);
  for (Chain c : kAllChains) {
    ASSERT_EQ(w.chains[c].rows(), e.chains[c].rows()) << to_string(c);
    ASSERT_EQ(w.chains[c].cols(), e.chains[c].cols()) << to_string(c);
    EXPECT_LT((w.chains[c] - e.chains[c]).cwiseAbs().maxCoeff(), kTol) << to_string(c);
  }
}

TEST(SimulateSubModel, AddsTheOperatingPointAroundTheStateSpaceResponse) {
  // x+ = 0.5 x + (u - 2), y = 3 x + 0.25 (u - 2) + 10, x0 = 1, u = 2, 4, 6:
  //   t=0: y = 3 + 0 + 10 = 13,       x1 = 0.5 + 0 = 0.5
  //   t=1: y = 1.5 + 0.5 + 10 = 12,   x2 = 0.25 + 2 = 2.25
  //   t=2: y = 6.75 + 1 + 10 = 17.75
  SubModel s;
  s.model = {Eigen::MatrixXd::Constant(1, 1, 0.5),
             Eigen::MatrixXd::Ones(1, 1),
             Eigen::MatrixXd::Constant(1, 1, 3),
             Eigen::MatrixXd::Constant(1, 1, 0.25)};
  s.operating_point = {Eigen::VectorXd::Constant(1, 2), Eigen::VectorXd::Constant(1, 10)};
  const Eigen::MatrixXd y =
      simulate_sub_model(s, Eigen::RowVector3d(2, 4, 6), Eigen::VectorXd::Ones(1));
  ASSERT_EQ(y.rows(), 1);
  ASSERT_EQ(y.cols(), 3);
  EXPECT_DOUBLE_EQ(y(0, 0), 13);
  EXPECT_DOUBLE_EQ(y(0, 1), 12);
  EXPECT_DOUBLE_EQ(y(0, 2), 17.75);
}

TEST(WalkFromPelvis, CascadeOutputIsTheClosedForm) {
  const LocomotionModel m = test::tiny_model();
  const InitialStates x0 = some_states();
  const Eigen::Matrix3Xd X = test::straight_path(40, kTheta, kSpeed, kHeight);
  const Eigen::VectorXd theta = Eigen::VectorXd::Constant(40, kTheta);
  const Walk w = walk_from_pelvis(m, {X, theta}, x0, 0);
  EXPECT_EQ(w.pelvis_position, X);
  EXPECT_EQ(w.heading_rad, theta);
  expect_walk_is(w, closed_form(x0, 40, kHeight));
}

TEST(WalkFromPelvis, WarmUpStartsTheCascadeEarlierOnTheWalksOwnPast) {
  // A straight walk's past (captured_past: repeated, or reflected when too short to repeat) is
  // the same walk extended backwards, so a warm-up of k frames is the cascade started k frames
  // earlier.
  const LocomotionModel m = test::tiny_model();
  const InitialStates x0 = some_states();
  const Eigen::Matrix3Xd X = test::straight_path(40, kTheta, kSpeed, kHeight);
  const Eigen::VectorXd theta = Eigen::VectorXd::Constant(40, kTheta);
  const Walk w = walk_from_pelvis(m, {X, theta}, x0, 12);
  EXPECT_EQ(w.pelvis_position.cols(), 40);
  EXPECT_LT((w.pelvis_position - X).norm(), kTol);
  expect_walk_is(w, closed_form(x0, 40, kHeight, 12));
  // The warm-up is capped at N - 1 frames.
  const Walk capped = walk_from_pelvis(m, {X.leftCols(5), theta.head(5)}, x0, 100);
  expect_walk_is(capped, closed_form(x0, 5, kHeight, 4));
}

TEST(WalkFromPelvis, IsDeterministicAndKeepsShapes) {
  const LocomotionModel m = test::tiny_model();
  const Eigen::Matrix3Xd X = test::straight_path(25, 0.3, 1.1, 0.9);
  const Eigen::VectorXd theta = Eigen::VectorXd::Constant(25, 0.3);
  const Walk a = walk_from_pelvis(m, {X, theta}, zero_initial_states(m), 7);
  const Walk b = walk_from_pelvis(m, {X, theta}, zero_initial_states(m), 7);
  EXPECT_EQ(a.pelvis_rotation, b.pelvis_rotation);
  for (std::size_t c = 0; c < 5; ++c) {
    const Chain k = kAllChains[c];
    EXPECT_EQ(a.chains[k], b.chains[k]);
    EXPECT_EQ(a.chains[k].rows(), 3 * kTinyChainJoints[c]);
    EXPECT_EQ(a.chains[k].cols(), 25);
  }
  EXPECT_EQ(a.pelvis_rotation.cols(), 25);
}

TEST(WalkFromPelvis, RejectsMismatchedStatesAndHeadings) {
  const LocomotionModel m = test::tiny_model();
  const Eigen::Matrix3Xd X = test::straight_path(10, 0, 1, 0.9);
  InitialStates bad = zero_initial_states(m);
  bad.x0[static_cast<std::size_t>(SubModelId::kS4)] = Eigen::VectorXd::Zero(3);
  EXPECT_THROW(walk_from_pelvis(m, {X, Eigen::VectorXd::Zero(10)}, bad, 0), std::invalid_argument);
  EXPECT_THROW(walk_from_pelvis(m, {X, Eigen::VectorXd::Zero(9)}, zero_initial_states(m), 0),
               std::invalid_argument);
  EXPECT_THROW(walk_along_smooth_path(m, {X, Eigen::VectorXd::Zero(10)}, 1.0, bad, 0),
               std::invalid_argument);
  EXPECT_THROW(
      walk_along_smooth_path(m, {X, Eigen::VectorXd::Zero(11)}, 1.0, zero_initial_states(m), 0),
      std::invalid_argument);
  try {
    walk_from_pelvis(m, {X, Eigen::VectorXd::Zero(10)}, bad, 0);
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("s4"), std::string::npos) << e.what();
  }
}

TEST(WalkAlongSmoothPath, AddsTheZigZagsInTheHeadingFrame) {
  // X = X_bar + R_y(theta) X_tilde, X_tilde_t = (0.04 cos(w t), 0.02, 0): walking along +X the
  // character's left (heading x) is world -Z. The zig-zags do not change the forward speed, and
  // the height rises by the bob's mean 0.02.
  const LocomotionModel m = test::tiny_model();
  const InitialStates x0 = some_states();
  const Eigen::Matrix3Xd smooth = test::straight_path(40, kTheta, kSpeed, kHeight);
  const Eigen::VectorXd theta = Eigen::VectorXd::Constant(40, kTheta);
  const Walk w = walk_along_smooth_path(m, {smooth, theta}, kSpeed, x0, 0);
  for (Eigen::Index t = 0; t < 40; ++t) {
    const double lateral = 0.04 * std::cos(test::kTinyZigzagRad * static_cast<double>(t));
    EXPECT_NEAR(w.pelvis_position(0, t), smooth(0, t), kTol) << t;
    EXPECT_NEAR(w.pelvis_position(1, t), kHeight + 0.02, kTol) << t;
    EXPECT_NEAR(w.pelvis_position(2, t), -lateral, kTol) << t;
  }
  expect_walk_is(w, closed_form(x0, 40, kHeight + 0.02));
}

TEST(InitialStates, ZeroAndNearestTrial) {
  LocomotionModel m = test::tiny_model();
  const InitialStates zero = zero_initial_states(m);
  for (std::size_t k = 0; k < kSubModelCount; ++k) {
    EXPECT_EQ(zero.x0[k].size(), m.models[k].model.states());
    EXPECT_TRUE(zero.x0[k].isZero(0));
  }
  for (double speed : {0.8, 1.25, 1.6}) {
    TrainingTrial t;
    t.speed_m_s = speed;
    m.trials.push_back(t);
  }
  for (std::size_t k = 0; k < kSubModelCount; ++k)
    for (std::size_t j = 0; j < 3; ++j)
      m.models[k].x0.push_back(
          Eigen::VectorXd::Constant(m.models[k].model.states(), static_cast<double>(10 * k + j)));
  EXPECT_EQ(nearest_trial(m, 1.3), 1u);
  const InitialStates x0 = trial_initial_states(m, 1);
  for (std::size_t k = 0; k < kSubModelCount; ++k) EXPECT_EQ(x0.x0[k], m.models[k].x0[1]);
  EXPECT_EQ(nearest_trial(m, 0.1), 0u);
  EXPECT_EQ(nearest_trial(m, 5.0), 2u);
}

// A clip as extract_gait_signals would give it for the walk w along `smooth`.
GaitSignals clip_of(const Walk& w, const Eigen::Matrix3Xd& smooth) {
  GaitSignals g;
  g.pelvis_position = w.pelvis_position;
  g.path.smooth = smooth;
  g.path.heading_rad = w.heading_rad;
  g.path.zigzag_local.resize(3, smooth.cols());
  for (Eigen::Index t = 0; t < smooth.cols(); ++t)
    g.path.zigzag_local.col(t) =
        heading_rotation(w.heading_rad(t)).transpose() * (w.pelvis_position.col(t) - smooth.col(t));
  g.pelvis_rotation = w.pelvis_rotation;
  g.chains = w.chains;
  return g;
}

TEST(InitialStates, StartPoseRecoversTheStatesThatMadeTheClip) {
  // Eq. (16) on the first s = 3 frames: every sub-model here is observable in 3 frames and the
  // clip is noise-free, so each x0 comes back to rounding.
  const LocomotionModel m = test::tiny_model();
  const InitialStates x0 = some_states();
  const Eigen::Matrix3Xd smooth = test::straight_path(20, kTheta, kSpeed, kHeight);
  const Eigen::VectorXd theta = Eigen::VectorXd::Constant(20, kTheta);
  const GaitSignals clip =
      clip_of(walk_along_smooth_path(m, {smooth, theta}, kSpeed, x0, 0), smooth);
  const InitialStates back = start_pose_initial_states(m, clip);
  for (std::size_t k = 0; k < kSubModelCount; ++k)
    EXPECT_LT((back.x0[k] - x0.x0[k]).norm(), 1e-9)
        << to_string(static_cast<SubModelId>(k)) << ": " << back.x0[k].transpose();
}

TEST(InitialStates, StartPoseNeedsBlockRowsFrames) {
  const LocomotionModel m = test::tiny_model();
  const Eigen::Matrix3Xd smooth = test::straight_path(20, kTheta, kSpeed, kHeight);
  const Eigen::VectorXd theta = Eigen::VectorXd::Constant(20, kTheta);
  const Walk w = walk_along_smooth_path(m, {smooth, theta}, kSpeed, zero_initial_states(m), 0);
  Walk cut = w;
  cut.pelvis_position = w.pelvis_position.leftCols(2);
  cut.heading_rad = w.heading_rad.head(2);
  cut.pelvis_rotation = w.pelvis_rotation.leftCols(2);
  for (Chain c : kAllChains) cut.chains[c] = w.chains[c].leftCols(2);
  EXPECT_THROW(start_pose_initial_states(m, clip_of(cut, smooth.leftCols(2))),
               std::invalid_argument);
}

}  // namespace
}  // namespace locoid
