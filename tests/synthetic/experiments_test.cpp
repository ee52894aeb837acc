#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>
#include <random>
#include <set>
#include <stdexcept>

#include "reference/ident/eigenvalues.hpp"
#include "reference/ident/singular_values.hpp"
#include "synthetic/random_system.hpp"

namespace locoid::synthetic {
namespace {

StateSpaceModel default_truth(std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  return random_system(rng, SystemSpec{});
}

TEST(SimulateExperiments, ShapesLengthsAndCleanOutputs) {
  const StateSpaceModel truth = default_truth(1);
  std::mt19937_64 rng(2);
  ExperimentSpec spec;
  spec.experiments = 6;
  spec.samples_min = 100;
  spec.samples_max = 200;
  const SyntheticData data = simulate_experiments(truth, rng, spec);
  ASSERT_EQ(data.experiments.size(), 6u);
  ASSERT_EQ(data.x0.size(), 6u);
  ASSERT_EQ(data.y_clean.size(), 6u);
  EXPECT_EQ(data.truth.A, truth.A);
  std::set<Eigen::Index> lengths;
  for (std::size_t j = 0; j < 6; ++j) {
    const Experiment& e = data.experiments[j];
    EXPECT_GE(e.samples(), 100);
    EXPECT_LE(e.samples(), 200);
    EXPECT_EQ(e.u.rows(), 2);
    EXPECT_EQ(e.u.cols(), e.samples());
    EXPECT_EQ(e.y.rows(), 3);
    EXPECT_EQ(data.x0[j].size(), 4);
    lengths.insert(e.samples());
    EXPECT_EQ(data.y_clean[j], simulate(truth, e.u, data.x0[j]));
    EXPECT_EQ(e.y, data.y_clean[j]);  // infinite SNR: no noise
  }
  EXPECT_GT(lengths.size(), 1u);
  EXPECT_GT((data.x0[0] - data.x0[1]).norm(), 0.0);
}

TEST(SimulateExperiments, DeterministicBySeed) {
  const StateSpaceModel truth = default_truth(3);
  ExperimentSpec spec;
  spec.snr_db = 20;
  spec.input = InputKind::kPrbs;
  std::mt19937_64 a(9), b(9);
  const SyntheticData x = simulate_experiments(truth, a, spec);
  const SyntheticData y = simulate_experiments(truth, b, spec);
  for (std::size_t j = 0; j < x.experiments.size(); ++j) {
    EXPECT_EQ(x.experiments[j].u, y.experiments[j].u);
    EXPECT_EQ(x.experiments[j].y, y.experiments[j].y);
    EXPECT_EQ(x.x0[j], y.x0[j]);
  }
}

TEST(SimulateExperiments, SnrAchievedPerChannel) {
  // The noise is i.i.d. Gaussian with exactly the target variance, so the measured noise power
  // is a scaled chi-square with N degrees of freedom: relative spread sqrt(2 / N) = 1% at
  // N = 20000, i.e. 0.043 dB. 0.25 dB is a ~6-sigma bound over 2 experiments x 3 channels.
  const StateSpaceModel truth = default_truth(4);
  for (double snr_db : {0.0, 10.0, 40.0}) {
    std::mt19937_64 rng(5);
    ExperimentSpec spec;
    spec.experiments = 2;
    spec.samples_min = spec.samples_max = 20000;
    spec.snr_db = snr_db;
    spec.input = InputKind::kLowPass;
    const SyntheticData data = simulate_experiments(truth, rng, spec);
    for (std::size_t j = 0; j < 2; ++j) {
      const Eigen::MatrixXd noise = data.experiments[j].y - data.y_clean[j];
      for (Eigen::Index i = 0; i < 3; ++i) {
        const double measured =
            10 * std::log10(data.y_clean[j].row(i).squaredNorm() / noise.row(i).squaredNorm());
        EXPECT_NEAR(measured, snr_db, 0.25) << "experiment " << j << " channel " << i;
        EXPECT_NEAR(noise.row(i).mean(), 0.0, 5 * noise.row(i).norm() / 20000);  // 5 sigma
      }
    }
  }
}

TEST(SimulateExperiments, X0Scale) {
  const StateSpaceModel truth = default_truth(6);
  std::mt19937_64 rng(7);
  ExperimentSpec spec;
  spec.x0_scale = 0.0;
  for (const auto& x0 : simulate_experiments(truth, rng, spec).x0) EXPECT_TRUE(x0.isZero(0.0));
}

TEST(SimulateExperiments, RejectsBadSpecs) {
  const StateSpaceModel truth = default_truth(8);
  std::mt19937_64 rng(9);
  auto with = [](auto edit) {
    ExperimentSpec spec;
    edit(spec);
    return spec;
  };
  EXPECT_THROW(simulate_experiments(truth, rng, with([](ExperimentSpec& s) { s.experiments = 0; })),
               std::invalid_argument);
  EXPECT_THROW(simulate_experiments(truth, rng, with([](ExperimentSpec& s) { s.samples_min = 0; })),
               std::invalid_argument);
  EXPECT_THROW(
      simulate_experiments(truth, rng, with([](ExperimentSpec& s) { s.samples_min = 500; })),
      std::invalid_argument);
  EXPECT_THROW(
      simulate_experiments(truth, rng, with([](ExperimentSpec& s) { s.snr_db = std::nan(""); })),
      std::invalid_argument);
  EXPECT_THROW(simulate_experiments(truth, rng, with([](ExperimentSpec& s) {
                                      s.snr_db = -std::numeric_limits<double>::infinity();
                                    })),
               std::invalid_argument);
  EXPECT_THROW(simulate_experiments(truth, rng, with([](ExperimentSpec& s) { s.x0_scale = -1; })),
               std::invalid_argument);
  StateSpaceModel broken = truth;
  broken.B.resize(3, 2);
  EXPECT_THROW(simulate_experiments(broken, rng, ExperimentSpec{}), std::invalid_argument);
}

TEST(SinusoidExperiments, MatchesTheFormulaAndTheRealization) {
  const std::vector<double> w = {0.0, 0.3, 1.1, std::numbers::pi};
  const std::vector<double> r = {0.99, 1.0, 0.97, 0.9};
  std::mt19937_64 rng(10);
  ExperimentSpec spec;
  spec.experiments = 3;
  spec.samples_min = 50;
  spec.samples_max = 80;
  spec.x0_scale = 2.0;
  const SyntheticData data = sinusoid_experiments(rng, w, r, 2, spec);
  const StateSpaceModel& truth = data.truth;
  ASSERT_EQ(truth.states(), 6);  // 1 + 2 + 2 + 1
  EXPECT_EQ(truth.inputs(), 0);
  EXPECT_EQ(truth.outputs(), 2);
  // Mixing M: the columns of C on the cosine states 0, 1, 3, 5.
  const Eigen::Index cos_state[] = {0, 1, 3, 5};
  for (std::size_t j = 0; j < 3; ++j) {
    const Experiment& e = data.experiments[j];
    EXPECT_EQ(e.u.rows(), 0);
    EXPECT_EQ(e.u.cols(), e.samples());
    EXPECT_EQ(e.y, data.y_clean[j]);
    EXPECT_TRUE(simulate_free(truth, data.x0[j], e.samples()).isApprox(e.y, 1e-13));
    for (Eigen::Index t = 0; t < e.samples(); ++t) {
      Eigen::Vector2d expected = Eigen::Vector2d::Zero();
      for (std::size_t k = 0; k < 4; ++k) {
        const Eigen::Index i = cos_state[k];
        // phi from the reported state: the cosine state is a cos(phi), the sine one a sin(phi).
        const double c = data.x0[j](i) / 2.0;
        const double s = (k == 0 || k == 3) ? 0.0 : data.x0[j](i + 1) / 2.0;
        if (k == 1 || k == 2) {
          EXPECT_NEAR(c * c + s * s, 1.0, 1e-14);
        }
        const double phi = std::atan2(s, c);
        const double value = (k == 0 || k == 3) ? c : std::cos(w[k] * static_cast<double>(t) + phi);
        const double sign = (k == 3 && t % 2 == 1) ? -1.0 : 1.0;  // cos(pi t + phi)
        expected += truth.C.col(i) * 2.0 * std::pow(r[k], static_cast<double>(t)) * value * sign;
      }
      EXPECT_NEAR((e.y.col(t) - expected).norm(), 0.0, 1e-11) << "t = " << t;
    }
  }
  // Minimal: observable (rank n observability matrix) and the eigenvalues are r e^{+-jw}.
  Eigen::MatrixXd O(12, 6);
  Eigen::MatrixXd CAk = truth.C;
  for (int k = 0; k < 6; ++k, CAk = CAk * truth.A) O.middleRows(2 * k, 2) = CAk;
  const Eigen::VectorXd sv = singular_values(O);
  EXPECT_GT(sv(5) / sv(0), 1e-8);
  const Eigen::VectorXcd eig = eigenvalues(truth.A);
  for (std::size_t k = 0; k < 4; ++k) {
    double best = 1;
    for (const auto& z : eig) best = std::min(best, std::abs(z - std::polar(r[k], w[k])));
    EXPECT_LT(best, 1e-14) << "component " << k;
  }
}

TEST(SinusoidExperiments, NoiseAndDeterminism) {
  ExperimentSpec spec;
  spec.samples_min = spec.samples_max = 10000;
  spec.snr_db = 10;
  std::mt19937_64 a(11), b(11);
  const SyntheticData x = sinusoid_experiments(a, {0.2, 0.7}, {1.0, 1.0}, 3, spec);
  const SyntheticData y = sinusoid_experiments(b, {0.2, 0.7}, {1.0, 1.0}, 3, spec);
  EXPECT_EQ(x.experiments[0].y, y.experiments[0].y);
  const Eigen::MatrixXd noise = x.experiments[0].y - x.y_clean[0];
  for (Eigen::Index i = 0; i < 3; ++i)  // 0.35 dB: 6 sigma of the chi-square at N = 10000
    EXPECT_NEAR(10 * std::log10(x.y_clean[0].row(i).squaredNorm() / noise.row(i).squaredNorm()),
                10.0,
                0.35);
}

TEST(SinusoidExperiments, RejectsBadArguments) {
  std::mt19937_64 rng(12);
  const ExperimentSpec spec;
  EXPECT_THROW(sinusoid_experiments(rng, {}, {}, 2, spec), std::invalid_argument);
  EXPECT_THROW(sinusoid_experiments(rng, {0.1, 0.2}, {1.0}, 2, spec), std::invalid_argument);
  EXPECT_THROW(sinusoid_experiments(rng, {0.1}, {1.0}, 0, spec), std::invalid_argument);
  EXPECT_THROW(sinusoid_experiments(rng, {-0.1}, {1.0}, 2, spec), std::invalid_argument);
  EXPECT_THROW(sinusoid_experiments(rng, {4.0}, {1.0}, 2, spec), std::invalid_argument);
  EXPECT_THROW(sinusoid_experiments(rng, {0.1}, {0.0}, 2, spec), std::invalid_argument);
  EXPECT_THROW(sinusoid_experiments(rng, {0.1, 0.1}, {0.9, 0.9}, 2, spec), std::invalid_argument);
  EXPECT_NO_THROW(sinusoid_experiments(rng, {0.1, 0.1}, {0.9, 0.8}, 2, spec));
}

}  // namespace
}  // namespace locoid::synthetic
