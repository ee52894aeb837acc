// The sustained, speed-aware zig-zag oscillator (reference/locomotion/gait_oscillator.hpp) and
// what it gives a walk along a path.
#include "reference/locomotion/gait_oscillator.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <numbers>

#include "metrics/gait_metrics.hpp"
#include "reference/ident/eigenvalues.hpp"
#include "reference/locomotion/path_walk.hpp"
#include "reference/locomotion/synthesize.hpp"
#include "tests/reference/locomotion/procedural_captures.hpp"

namespace locoid {
namespace {

// A real 2x2 block with eigenvalues rho e^{+-i w}.
Eigen::Matrix2d rotation_block(double rho, double w) {
  Eigen::Matrix2d b;
  b << std::cos(w), -std::sin(w), std::sin(w), std::cos(w);
  return rho * b;
}

TEST(GaitOscillator, ModesGoOntoTheUnitCircleAtExactHarmonicsWithTheirShape) {
  const double stride = 0.2;  // rad per frame
  Eigen::MatrixXd D = Eigen::MatrixXd::Zero(7, 7);
  D.block<2, 2>(0, 0) = rotation_block(0.97, 1.03 * stride);  // the stride, a little off
  D.block<2, 2>(2, 2) = rotation_block(0.95, 2.06 * stride);  // its second harmonic
  D.block<2, 2>(4, 4) = rotation_block(0.9, 0.3 * stride);    // slower than half a stride
  D(6, 6) = 0.5;
  Eigen::MatrixXd T = Eigen::MatrixXd::Identity(7, 7);
  T(0, 3) = 0.4;
  T(2, 6) = -0.7;
  T(5, 1) = 0.3;  // a non-orthogonal basis: the eigenvectors are not the axes
  StateSpaceModel m;
  m.A = T * D * T.inverse();
  m.C = Eigen::MatrixXd::Ones(2, 7);
  const double r = 1.2;
  const StateSpaceModel s = sustained_oscillator(m, stride, r);
  const EigenDecomposition before = eigen_decomposition(m.A);
  for (Eigen::Index k = 0; k < 7; ++k) {
    const std::complex<double> l = before.values(k);
    const Eigen::VectorXcd v = before.vectors.col(k);
    const double h = std::round(std::abs(std::arg(l)) / stride);
    const std::complex<double> expected =
        std::abs(l.imag()) < 1e-12 || h == 0
            ? l
            : std::polar(1.0, std::copysign(h * r * stride, std::arg(l)));
    // The same eigenvector, the new eigenvalue.
    EXPECT_LT((s.A.cast<std::complex<double>>() * v - expected * v).norm(), 1e-12) << l;
  }
  EXPECT_EQ(s.C, m.C);
}

TEST(GaitOscillator, ModesThatAreNotTheGaitNeverGrow) {
  // An identified slow mode outside the unit circle (|lambda| 1.02, a quarter of the stride's
  // frequency) and a real one at 1.05: kept at their frequencies but on the circle, so that a
  // walk's zig-zag does not grow (the active walks' model: 0.5 m off the path in 7 s).
  const double stride = 0.2;
  Eigen::MatrixXd A = Eigen::MatrixXd::Zero(5, 5);
  A.block<2, 2>(0, 0) = rotation_block(0.97, stride);
  A.block<2, 2>(2, 2) = rotation_block(1.02, 0.25 * stride);
  A(4, 4) = 1.05;
  StateSpaceModel m;
  m.A = A;
  m.C = Eigen::MatrixXd::Ones(1, 5);
  const EigenDecomposition after = eigen_decomposition(sustained_oscillator(m, stride, 1.0).A);
  for (Eigen::Index k = 0; k < 5; ++k) {
    EXPECT_NEAR(std::abs(after.values(k)), 1.0, 1e-12) << after.values(k);
    if (std::abs(after.values(k).imag()) > 1e-12 && std::abs(std::arg(after.values(k))) < 0.1) {
      EXPECT_NEAR(std::abs(std::arg(after.values(k))), 0.25 * stride, 1e-12);
    }
  }
}

TEST(GaitOscillator, RefusesAFrequencyPastNyquist) {
  StateSpaceModel m;
  m.A = rotation_block(0.99, 0.8);
  m.C = Eigen::MatrixXd::Ones(1, 2);
  EXPECT_NO_THROW(sustained_oscillator(m, 0.8, 3.9));
  EXPECT_THROW(sustained_oscillator(m, 0.8, 4.0), std::invalid_argument);
  EXPECT_THROW(sustained_oscillator(m, 0.8, 0.0), std::invalid_argument);
}

TEST(GaitOscillator, StepFrequencyFollowsThePublishedRelation) {
  EXPECT_DOUBLE_EQ(step_frequency_at(1.2, 1.2, 1.8), 1.8);
  EXPECT_NEAR(step_frequency_at(1.6, 0.8, 1.5), 1.5 * std::pow(2.0, 0.58), 1e-12);
  EXPECT_THROW(step_frequency_at(0, 1, 1), std::invalid_argument);
}

TEST(GaitOscillator, AWalkAlongALineKeepsItsGaitAndItsCadenceFollowsSpeed) {
  // Learned on procedural trials (1.0-1.6 m/s), walked along a 45 m line: the knee range of the
  // last 10 s within 15 % of the first 10 s's (the free response of this model, rho(A) > 1,
  // grows by a factor 19), and
  // the cadence at 1.6 m/s at least 1.15 times that at 0.8 m/s.
  const LocomotionModel model = learn_locomotion(test::procedural_captures(8, 3), {});
  const auto walk = [&](double speed, ZigzagOscillator oscillator) {
    const Walk w = test::walk_line(model, 45, speed, oscillator).walk;
    return metrics::gait_metrics(model.skeleton, model.chains, walk_motion(model, w), 1.0);
  };
  const metrics::GaitMetrics sustained = walk(1.3, ZigzagOscillator::kSustained);
  const metrics::GaitMetrics free = walk(1.3, ZigzagOscillator::kFreeResponse);
  EXPECT_GT(sustained.duration_s, 30);
  EXPECT_NEAR(sustained.knee_trend, 1, 0.15);
  EXPECT_GT(sustained.knee_range_deg, 15);
  EXPECT_FALSE(std::abs(free.knee_trend - 1) < 0.15) << free.knee_trend;
  const metrics::GaitMetrics slow = walk(0.8, ZigzagOscillator::kSustained);
  const metrics::GaitMetrics fast = walk(1.6, ZigzagOscillator::kSustained);
  EXPECT_GE(fast.cadence_steps_min, 1.15 * slow.cadence_steps_min);
}

TEST(GaitOscillator, BobGrowsAsTheSquareOfTheStepLength) {
  EXPECT_DOUBLE_EQ(bob_amplitude_ratio(0.7, 0.7), 1);
  EXPECT_DOUBLE_EQ(bob_amplitude_ratio(1.4, 0.7), 4);
  EXPECT_THROW(bob_amplitude_ratio(0, 0.7), std::invalid_argument);
  EXPECT_THROW(bob_amplitude_ratio(0.7, NAN), std::invalid_argument);
  // Walked: two speeds below every training trial's (1.0-1.6 m/s) share the slowest trial's
  // zig-zag, so their bobs differ by the step lengths alone: s ~ v^0.42, the bob ~ v^0.84.
  const LocomotionModel model = learn_locomotion(test::procedural_captures(8, 3), {});
  const auto bob = [&](double speed) {
    const Eigen::VectorXd y = test::walk_line(model, 30, speed).walk.pelvis_position.row(1);
    const Eigen::Index n = y.size();
    const auto middle = y.segment(n / 4, n / 2);  // away from the warm-up's and the end's frames
    return middle.maxCoeff() - middle.minCoeff();
  };
  // Tolerance: the peaks are sampled at 30 fps over about 20 bob cycles, within 1 % each; 0.02
  // on the ratio (about 1.2) is under 2 %.
  EXPECT_NEAR(bob(0.75) / bob(0.6), std::pow(0.75 / 0.6, 0.84), 0.02);
}

}  // namespace
}  // namespace locoid
