#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <span>
#include <stdexcept>
#include <vector>

#include "metrics/model_scores.hpp"

namespace locoid::metrics {
namespace {

constexpr double kFitTol = 1e-10;

/// y = gain u, order 0, one input and one output.
StateSpaceModel static_gain(double gain) {
  StateSpaceModel model;
  model.A = Eigen::MatrixXd(0, 0);
  model.B = Eigen::MatrixXd(0, 1);
  model.C = Eigen::MatrixXd(1, 0);
  model.D = Eigen::MatrixXd::Constant(1, 1, gain);
  return model;
}

/// A zero-mean input: +-1 alternating.
Experiment alternating(Eigen::Index N, double gain, double offset = 0) {
  Experiment e;
  e.u.resize(1, N);
  for (Eigen::Index t = 0; t < N; ++t) e.u(0, t) = t % 2 == 0 ? 1.0 : -1.0;
  e.y = (gain * e.u).array() + offset;
  return e;
}

TEST(SimulationFit, HandComputed) {
  const std::vector<Experiment> data = {alternating(100, 2.0), alternating(50, 2.0)};
  const std::vector<Eigen::VectorXd> x0(2, Eigen::VectorXd(0));
  // Exact model: 100 %.
  FitScores s = simulation_fit(static_gain(2.0), data, x0);
  EXPECT_NEAR(s.fit_percent(0), 100.0, kFitTol);
  EXPECT_NEAR(s.vaf_percent(0), 100.0, kFitTol);
  // Half the gain: error u, deviation 2u -> fit 50 %, VAF 1 - 1/4 = 75 %.
  s = simulation_fit(static_gain(1.0), data, x0);
  EXPECT_NEAR(s.fit_percent(0), 50.0, kFitTol);
  EXPECT_NEAR(s.vaf_percent(0), 75.0, kFitTol);
  EXPECT_NEAR(s.fit_percent_mean, 50.0, kFitTol);
  EXPECT_NEAR(s.fit_percent_min, 50.0, kFitTol);
  EXPECT_NEAR(s.vaf_percent_mean, 75.0, kFitTol);
  // Zero model: fit 0 %, VAF 0 %.
  s = simulation_fit(static_gain(0.0), data, x0);
  EXPECT_NEAR(s.fit_percent(0), 0.0, kFitTol);
  EXPECT_NEAR(s.vaf_percent(0), 0.0, kFitTol);
}

TEST(SimulationFit, VafIgnoresAConstantOffsetFitDoesNot) {
  // y = 2u + 5 predicted as 2u: the error is the constant 5, whose variance is 0.
  const std::vector<Experiment> data = {alternating(100, 2.0, 5.0)};
  const std::vector<Eigen::VectorXd> x0(1, Eigen::VectorXd(0));
  const FitScores s = simulation_fit(static_gain(2.0), data, x0);
  EXPECT_NEAR(s.vaf_percent(0), 100.0, kFitTol);
  EXPECT_NEAR(s.fit_percent(0), 100.0 * (1 - 5.0 / 2.0), kFitTol);
}

TEST(SimulationFit, VafStableUnderALargeOffset) {
  // A constant error of 1e8 on a unit-variance signal: mean(e^2) - mean(e)^2 would lose all the
  // digits (1e16 - 1e16); the merged deviations give var(e) = 0 exactly.
  const std::vector<Experiment> data = {alternating(100, 1.0, 1e8), alternating(37, 1.0, 1e8)};
  const std::vector<Eigen::VectorXd> x0(2, Eigen::VectorXd(0));
  EXPECT_NEAR(simulation_fit(static_gain(1.0), data, x0).vaf_percent(0), 100.0, kFitTol);
  // Different offsets per experiment: the error takes two values, its variance is known.
  const std::vector<Experiment> two = {alternating(100, 1.0, 1e8), alternating(100, 1.0, 1e8 + 2)};
  // var(u) over both = 1 (mean 0); var(y) = 1 + 1 = 2; the error is 1e8 or 1e8 + 2: variance 1.
  EXPECT_NEAR(simulation_fit(static_gain(1.0), two, x0).vaf_percent(0), 50.0, 1e-6);
}

TEST(SimulationFit, OperatingPointIsAddedBack) {
  // Data around u = 1, y = 3: y - 3 = 2 (u - 1).
  std::vector<Experiment> data = {alternating(100, 2.0)};
  data[0].u.array() += 1.0;
  data[0].y.array() += 3.0;
  const std::vector<Eigen::VectorXd> x0(1, Eigen::VectorXd(0));
  OperatingPoint op;
  op.u_mean = Eigen::VectorXd::Constant(1, 1.0);
  op.y_mean = Eigen::VectorXd::Constant(1, 3.0);
  EXPECT_NEAR(simulation_fit(static_gain(2.0), data, x0, op).fit_percent(0), 100.0, kFitTol);
  // Without it the prediction 2u + 2 misses y = 2u + 3 by 1: fit 100 (1 - 1 / 2) = 50 %.
  EXPECT_NEAR(simulation_fit(static_gain(2.0), data, x0).fit_percent(0), 50.0, kFitTol);
  op.u_mean.resize(2);
  EXPECT_THROW(simulation_fit(static_gain(2.0), data, x0, op), std::invalid_argument);
}

TEST(SimulationFit, UsesEachExperimentsInitialState) {
  // x_{t+1} = 0.5 x, y = x: the whole output is the free response of x0.
  StateSpaceModel model;
  model.A = Eigen::MatrixXd::Constant(1, 1, 0.5);
  model.B = Eigen::MatrixXd::Zero(1, 1);
  model.C = Eigen::MatrixXd::Ones(1, 1);
  model.D = Eigen::MatrixXd::Zero(1, 1);
  std::vector<Experiment> data(2);
  std::vector<Eigen::VectorXd> x0 = {Eigen::VectorXd::Constant(1, 1.0),
                                     Eigen::VectorXd::Constant(1, -2.0)};
  for (std::size_t j = 0; j < 2; ++j) {
    data[j].u = Eigen::MatrixXd::Zero(1, 20);
    data[j].y = simulate_free(model, x0[j], 20);
  }
  EXPECT_NEAR(simulation_fit(model, data, x0).fit_percent(0), 100.0, kFitTol);
  std::swap(x0[0], x0[1]);
  EXPECT_LT(simulation_fit(model, data, x0).fit_percent(0), 0.0);
}

TEST(SimulationFit, OutputOnlyAcceptsEmptyInputs) {
  StateSpaceModel model;
  model.A = Eigen::MatrixXd::Constant(1, 1, -0.9);
  model.B = Eigen::MatrixXd(1, 0);
  model.C = Eigen::MatrixXd::Ones(2, 1);
  model.D = Eigen::MatrixXd(2, 0);
  const Eigen::VectorXd x0 = Eigen::VectorXd::Ones(1);
  std::vector<Experiment> data(2);
  data[0].u = Eigen::MatrixXd(0, 30);  // 0 x N
  data[0].y = simulate_free(model, x0, 30);
  data[1].y = simulate_free(model, x0, 10);  // u left 0 x 0
  const FitScores s = simulation_fit(model, data, std::vector<Eigen::VectorXd>(2, x0));
  ASSERT_EQ(s.fit_percent.size(), 2);
  EXPECT_NEAR(s.fit_percent_min, 100.0, kFitTol);
}

TEST(SimulationFit, ConstantChannel) {
  const std::vector<Eigen::VectorXd> x0(1, Eigen::VectorXd(0));
  Experiment e = alternating(10, 0.0);  // y == 0
  EXPECT_EQ(simulation_fit(static_gain(0.0), {&e, 1}, x0).fit_percent(0), 100.0);
  EXPECT_EQ(simulation_fit(static_gain(1.0), {&e, 1}, x0).fit_percent(0),
            -std::numeric_limits<double>::infinity());
}

TEST(SimulationFit, RejectsBadArguments) {
  const StateSpaceModel model = static_gain(1.0);
  const std::vector<Experiment> data = {alternating(10, 1.0)};
  const std::vector<Eigen::VectorXd> x0(1, Eigen::VectorXd(0));
  EXPECT_THROW(simulation_fit(model, std::span<const Experiment>(), {}), std::invalid_argument);
  EXPECT_THROW(simulation_fit(model, data, {}), std::invalid_argument);
  EXPECT_THROW(
      simulation_fit(model, data, std::vector<Eigen::VectorXd>(1, Eigen::VectorXd::Zero(2))),
      std::invalid_argument);
  std::vector<Experiment> bad = data;
  bad[0].u.resize(2, 10);
  EXPECT_THROW(simulation_fit(model, bad, x0), std::invalid_argument);
  bad = data;
  bad[0].y.resize(2, 10);
  EXPECT_THROW(simulation_fit(model, bad, x0), std::invalid_argument);
  bad = data;
  bad[0].u.resize(1, 9);
  EXPECT_THROW(simulation_fit(model, bad, x0), std::invalid_argument);
  bad = data;
  bad[0].y(0, 3) = std::nan("");
  EXPECT_THROW(simulation_fit(model, bad, x0), std::invalid_argument);
  bad = {Experiment{Eigen::MatrixXd(1, 0), Eigen::MatrixXd(1, 0)}};
  EXPECT_THROW(simulation_fit(model, bad, x0), std::invalid_argument);
}

}  // namespace
}  // namespace locoid::metrics
