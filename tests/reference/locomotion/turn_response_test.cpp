// The turn response (reference/locomotion/turn_response.hpp).
#include "reference/locomotion/turn_response.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <vector>

#include "reference/locomotion/gait_signals.hpp"
#include "reference/locomotion/learn.hpp"
#include "reference/locomotion/leg_kinematics.hpp"
#include "tests/reference/locomotion/procedural_captures.hpp"

namespace locoid {
namespace {

// A walk at speed v around a circle of radius r, turning left (turn = +1) or right (-1), with
// its PS inputs and heading.
struct Circle {
  Eigen::MatrixXd ps_inputs;
  Eigen::VectorXd heading;
};
Circle circle(double v, double r, double turn, int frames, double dt) {
  Eigen::Matrix3Xd X(3, frames);
  Eigen::VectorXd heading(frames);
  for (int t = 0; t < frames; ++t) {
    const double arc = v * dt * t / r;  // the angle walked
    heading(t) = turn * arc;
    // Facing (sin heading, 0, cos heading) in BVH's X-Z plane, the centre to the turn's side.
    X.col(t) << turn * r * (1 - std::cos(arc)), 0.9, r * std::sin(arc);
  }
  return {pelvis_motion_inputs(X, heading, dt), heading};
}

TEST(TurnInputs, AreTheTurnRateAndTheCentripetalAcceleration) {
  const double v = 1.2, r = 2.0, dt = 1.0 / 30;
  for (const double turn : {1.0, -1.0}) {
    const Circle c = circle(v, r, turn, 90, dt);
    const Eigen::MatrixXd u = turn_inputs(c.ps_inputs, c.heading, dt);
    // 1e-3: central differences of the circle's position, second order in v dt / r = 0.02.
    for (Eigen::Index t = 1; t + 1 < u.cols(); ++t) {
      EXPECT_NEAR(u(0, t), turn * v / r, 1e-3) << t;
      EXPECT_NEAR(u(1, t), turn * v * v / r, 1e-3) << t;
    }
  }
  EXPECT_THROW(turn_inputs(Eigen::MatrixXd::Zero(3, 5), Eigen::VectorXd::Zero(5), dt),
               std::invalid_argument);
}

TEST(FitTurnGain, RecoversTheGainFromTurnsBothWaysAndNothingFromOneWay) {
  const double dt = 1.0 / 30;
  Eigen::Matrix<double, 3, 2> G;
  G << 0.1, -0.02, 0.2, -0.05, 0.01, -0.06;
  std::vector<Eigen::MatrixXd> residuals, inputs;
  for (const auto& [v, r, turn] : {std::tuple{1.0, 2.0, 1.0}, {1.4, 2.1, -1.0}, {0.9, 3.0, 1.0}}) {
    const Circle c = circle(v, r, turn, 60, dt);
    inputs.push_back(turn_inputs(c.ps_inputs, c.heading, dt));
    residuals.push_back(G * inputs.back());
  }
  // 1e-9: an exact linear relation; the turns are balanced (left 20, right 27 of sum omega^2)
  // and the speeds differ, so the 2 x 2 Gram is well conditioned.
  EXPECT_NEAR((fit_turn_gain(residuals, inputs, dt) - G).cwiseAbs().maxCoeff(), 0.0, 1e-9);
  // Left turns only: an extrapolation to the right ones, not fitted.
  const std::vector<Eigen::MatrixXd> left_r = {residuals[0], residuals[2]};
  const std::vector<Eigen::MatrixXd> left_u = {inputs[0], inputs[2]};
  EXPECT_TRUE(fit_turn_gain(left_r, left_u, dt).isZero());
  // A residual the turns do not explain (alternating +-1 each frame): chance correlations only,
  // below kTurnMinExplained, not fitted.
  std::vector<Eigen::MatrixXd> noise;
  for (const Eigen::MatrixXd& u : inputs) {
    Eigen::MatrixXd r(3, u.cols());
    for (Eigen::Index t = 0; t < u.cols(); ++t) r.col(t).setConstant(t % 2 == 0 ? 1.0 : -1.0);
    noise.push_back(r);
  }
  EXPECT_TRUE(fit_turn_gain(noise, inputs, dt).isZero());
  // No turning at all: nothing to learn.
  EXPECT_TRUE(
      fit_turn_gain({Eigen::MatrixXd::Ones(3, 40)}, {Eigen::MatrixXd::Zero(2, 40)}, dt).isZero());
  EXPECT_THROW(fit_turn_gain({Eigen::MatrixXd::Zero(3, 4)}, {Eigen::MatrixXd::Zero(2, 5)}, dt),
               std::invalid_argument);
}

TEST(FitTurnGain, StraightWalkingsWobbleIsNoTurn) {
  // The heading of a straight walk wobbles +-0.1 rad/s at the stride frequency (below the
  // excitation test's 0.17 rad/s), and the residual follows it exactly: a perfect fit of a
  // wobble, but no turn to learn from, so the response stays neutral.
  const double dt = 1.0 / 30;
  std::vector<Eigen::MatrixXd> residuals, inputs;
  for (const double v : {1.0, 1.2, 1.4}) {
    Eigen::MatrixXd u(2, 300);
    for (Eigen::Index t = 0; t < u.cols(); ++t) {
      u(0, t) = 0.1 * std::sin(2 * std::numbers::pi * 0.9 * dt * static_cast<double>(t));
      u(1, t) = v * u(0, t);
    }
    inputs.push_back(u);
    residuals.push_back(Eigen::MatrixXd::Constant(3, 2, 0.3) * u);
  }
  EXPECT_TRUE(fit_turn_gain(residuals, inputs, dt).isZero());
  // The same relation on real turns (0.5 rad/s for 2 s each way) is learned.
  for (Eigen::MatrixXd& u : inputs) u *= 5;
  for (std::size_t j = 0; j < inputs.size(); ++j)
    residuals[j] = Eigen::MatrixXd::Constant(3, 2, 0.3) * inputs[j];
  EXPECT_FALSE(fit_turn_gain(residuals, inputs, dt).isZero());
}

TEST(TurnResponseLimit, IsTheLargestTrainingResponseAndClampsBeyondIt) {
  Eigen::Matrix<double, 3, 2> G;
  G << -26.2, 27.0, 0.1, 0.0, 0.0, 0.2;  // a pitch row of two cancelling terms
  Eigen::MatrixXd u(2, 3);
  u << 0.5, -0.4, 0.1, 0.5, -0.45, 0.1;  // the training: v omega about omega
  const Eigen::Vector3d limit = turn_response_limit(G, {u});
  EXPECT_NEAR(limit(0), (G.row(0) * u).cwiseAbs().maxCoeff(), 1e-12);
  EXPECT_NEAR(limit(1), 0.05, 1e-12);
  EXPECT_NEAR(limit(2), 0.1, 1e-12);
  // A fast tight turn the training never showed (omega 0.5, v omega 1.2): its terms no longer
  // cancel, and the response is held at the training's.
  Eigen::MatrixXd turn(2, 1);
  turn << 0.5, 1.2;
  const Eigen::MatrixXd r = clamp_turn_response(G * turn, limit);
  EXPECT_NEAR(std::abs(r(0, 0)), limit(0), 1e-12);
  EXPECT_GT(std::abs((G * turn)(0, 0)), 10 * limit(0));
  EXPECT_THROW(clamp_turn_response(Eigen::MatrixXd::Zero(2, 1), limit), std::invalid_argument);
}

TEST(TurnInputLimit, IsTheTrainingRangeAndClampsBeyondIt) {
  const double dt = 1.0 / 30;
  // Two training trials: a faster, wider left turn (0.8 rad/s, 1.28 m/s^2) and a slower,
  // tighter right one (1.0 rad/s, 1.0 m/s^2); each input's limit comes from a different trial.
  const Circle left = circle(1.6, 2.0, 1.0, 60, dt), right = circle(1.0, 1.0, -1.0, 60, dt);
  const Eigen::Vector2d limit = turn_input_limit({turn_inputs(left.ps_inputs, left.heading, dt),
                                                  turn_inputs(right.ps_inputs, right.heading, dt)});
  // 1e-3 as above: the central differences of the circles.
  EXPECT_NEAR(limit(0), 1.0, 1e-3);
  EXPECT_NEAR(limit(1), 1.6 * 1.6 / 2.0, 1e-3);
  // A turn of 1.6 rad/s at 1.6 m/s is fed to G at the limit, its sign kept; gentler ones as they
  // are.
  const Circle tight = circle(1.6, 1.0, -1.0, 30, dt);  // 1.6 rad/s, 2.56 m/s^2
  const Eigen::MatrixXd u = turn_inputs(tight.ps_inputs, tight.heading, dt);
  const Eigen::MatrixXd clamped = clamp_turn_inputs(u, limit);
  for (Eigen::Index t = 0; t < u.cols(); ++t) {
    EXPECT_DOUBLE_EQ(clamped(0, t), -limit(0)) << t;
    EXPECT_DOUBLE_EQ(clamped(1, t), -limit(1)) << t;
  }
  const Eigen::MatrixXd gentle = turn_inputs(left.ps_inputs, left.heading, dt);
  EXPECT_EQ(clamp_turn_inputs(gentle, limit), gentle);
  EXPECT_THROW(clamp_turn_inputs(Eigen::MatrixXd::Zero(3, 4), limit), std::invalid_argument);
  EXPECT_THROW(turn_input_limit({Eigen::MatrixXd::Zero(1, 4)}), std::invalid_argument);
}

TEST(TurnHipsBack, KeepsTheLegsWhereThePelvisTurns) {
  // The pelvis turned by a few degrees about every axis (what G adds); with the hips turned
  // back, every leg joint has the world pose it had, and the pelvis has turned.
  const LocomotionModel model = learn_locomotion(test::procedural_captures(6, 7), {});
  const Walk walk = test::walk_line(model, 4, 1.3).walk;
  Walk turned = walk;
  turned.pelvis_rotation.row(0).array() += 0.03;
  turned.pelvis_rotation.row(1).array() += 0.10;
  turned.pelvis_rotation.row(2).array() -= 0.05;
  turn_hips_back(model, walk.pelvis_rotation, turned.pelvis_rotation, turned.chains);
  LegKinematics before(model, walk), after(model, turned);
  double legs = 0, pelvis = 0;
  for (Eigen::Index t = 0; t < walk.pelvis_position.cols(); ++t) {
    before.pose(t);
    after.pose(t);
    pelvis = std::max(
        pelvis,
        before.rotation(model.chains.pelvis).angularDistance(after.rotation(model.chains.pelvis)));
    for (Chain c : {Chain::kRightLeg, Chain::kLeftLeg}) {
      // The hip joint sits on the pelvis and moves with it; the leg below keeps its shape.
      const int hip = model.chains.chain(c).front();
      for (int j : model.chains.chain(c)) {
        legs = std::max(legs, before.rotation(j).angularDistance(after.rotation(j)));
        legs = std::max(legs,
                        ((before.position(j) - before.position(hip)) -
                         (after.position(j) - after.position(hip)))
                            .norm());
      }
    }
  }
  EXPECT_GT(pelvis, 0.05);
  // 1e-9 (radians, file units of ~1 m legs): one rotation composed and undone in doubles.
  EXPECT_LT(legs, 1e-9) << "pelvis turned by " << pelvis;
}

}  // namespace
}  // namespace locoid
