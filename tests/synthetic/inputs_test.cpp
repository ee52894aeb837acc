#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <numbers>
#include <random>
#include <set>
#include <stdexcept>

#include "synthetic/random_system.hpp"

namespace locoid::synthetic {
namespace {

constexpr double kTol = 1e-12;
constexpr InputKind kAllKinds[] = {
    InputKind::kWhiteGaussian, InputKind::kPrbs, InputKind::kMultisine, InputKind::kLowPass};

/// |DFT_k|^2 of a real signal, naive O(N^2) with a twiddle table: an oracle, not an FFT.
Eigen::VectorXd periodogram(const Eigen::RowVectorXd& x) {
  const Eigen::Index N = x.size();
  Eigen::VectorXcd twiddle(N);
  for (Eigen::Index t = 0; t < N; ++t)
    twiddle(t) =
        std::polar(1.0, -2.0 * std::numbers::pi * static_cast<double>(t) / static_cast<double>(N));
  Eigen::VectorXd P(N);
  for (Eigen::Index k = 0; k < N; ++k) {
    std::complex<double> sum = 0;
    for (Eigen::Index t = 0; t < N; ++t) sum += x(t) * twiddle((k * t) % N);
    P(k) = std::norm(sum);
  }
  return P;
}

double lag_correlation(const Eigen::RowVectorXd& x, Eigen::Index lag) {
  const Eigen::Index N = x.size();
  return x.head(N - lag).dot(x.tail(N - lag)) / x.squaredNorm();
}

TEST(MakeInput, UnitVarianceZeroMeanEveryKind) {
  for (InputKind kind : kAllKinds) {
    std::mt19937_64 rng(1);
    const Eigen::MatrixXd u = make_input(rng, kind, 3, 500);
    ASSERT_EQ(u.rows(), 3);
    ASSERT_EQ(u.cols(), 500);
    for (Eigen::Index i = 0; i < 3; ++i) {
      EXPECT_NEAR(u.row(i).mean(), 0.0, kTol) << to_string(kind);
      EXPECT_NEAR(u.row(i).squaredNorm() / 500.0, 1.0, kTol) << to_string(kind);
    }
  }
}

TEST(MakeInput, DeterministicBySeedAndChannelsDiffer) {
  for (InputKind kind : kAllKinds) {
    std::mt19937_64 a(5), b(5);
    const Eigen::MatrixXd u = make_input(a, kind, 2, 300);
    EXPECT_EQ(u, make_input(b, kind, 2, 300)) << to_string(kind);
    EXPECT_GT((u.row(0) - u.row(1)).norm(), 1.0) << to_string(kind);
  }
}

TEST(MakeInput, PrbsHasTwoLevelsAndSwitchesOnTheHoldGrid) {
  std::mt19937_64 rng(2);
  InputOptions options;
  options.prbs_hold = 4;
  const Eigen::RowVectorXd u = make_input(rng, InputKind::kPrbs, 1, 4000, options).row(0);
  std::set<double> levels(u.data(), u.data() + u.size());
  EXPECT_EQ(levels.size(), 2u);
  Eigen::Index first_switch = -1;
  for (Eigen::Index t = 1; t < u.size(); ++t) {
    if (u(t) == u(t - 1)) continue;
    if (first_switch < 0) first_switch = t;  // the grid's phase: the first hold is shortened
    EXPECT_EQ((t - first_switch) % options.prbs_hold, 0) << "switch at t = " << t;
  }
}

TEST(MakeInput, PrbsHoldColoursTheSpectrum) {
  // A hold of h gives lag-1 autocorrelation (h - 1) / h; a hold of 1 is white. The estimate's
  // standard deviation is about 1 / sqrt(N) = 0.006 at N = 30000, so 0.03 is a 5-sigma bound.
  for (Eigen::Index hold : {1, 3}) {
    std::mt19937_64 rng(3);
    InputOptions options;
    options.prbs_hold = hold;
    const Eigen::RowVectorXd u = make_input(rng, InputKind::kPrbs, 1, 30000, options).row(0);
    EXPECT_NEAR(
        lag_correlation(u, 1), static_cast<double>(hold - 1) / static_cast<double>(hold), 0.03);
  }
}

TEST(MakeInput, MultisineLivesOnItsBinsWithEqualAmplitude) {
  const Eigen::Index N = 400;
  std::mt19937_64 rng(4);
  InputOptions options;
  options.multisine_max_lines = 64;
  const Eigen::VectorXd P =
      periodogram(make_input(rng, InputKind::kMultisine, 1, N, options).row(0));
  std::set<Eigen::Index> lines;  // the documented rule: ceil((l + 1) bins / lines)
  const Eigen::Index bins = (N - 1) / 2;
  for (Eigen::Index l = 0; l < 64; ++l) lines.insert(((l + 1) * bins + 63) / 64);
  ASSERT_EQ(lines.size(), 64u);
  const double total = P.sum();
  for (Eigen::Index k = 0; k <= N / 2; ++k) {
    if (lines.count(k)) {
      // N^2 / 4 a^2 with 64 a^2 / 2 = 1 (unit variance): every line carries 1/64 of the power.
      EXPECT_NEAR(P(k), static_cast<double>(N * N) / 4.0 / 32.0, 1e-8 * total) << "bin " << k;
    } else {
      EXPECT_LT(P(k), 1e-20 * total) << "bin " << k;
    }
  }
}

TEST(MakeInput, MultisineUsesEveryBinWhenFew) {
  const Eigen::Index N = 41;  // 20 bins < 128 lines: all of them
  std::mt19937_64 rng(5);
  const Eigen::VectorXd P = periodogram(make_input(rng, InputKind::kMultisine, 1, N).row(0));
  for (Eigen::Index k = 1; k <= 20; ++k) EXPECT_GT(P(k), 1.0) << "bin " << k;
  EXPECT_LT(P(0), 1e-20);
}

TEST(MakeInput, LowPassMatchesTheButterworthShape) {
  // Fraction of power below the cutoff: from |H|^2 = 1 / (1 + (tan(w/2) / tan(wc/2))^4) by the
  // midpoint rule, against the periodogram of one long record (N = 4096). Each DFT bin is a
  // chi-square variable; the summed fraction over ~500 bins is accurate to about 2%.
  const Eigen::Index N = 4096;
  const double wc = 0.25 * std::numbers::pi;
  auto H2 = [&](double w) { return 1.0 / (1.0 + std::pow(std::tan(w / 2) / std::tan(wc / 2), 4)); };
  double below = 0, all = 0;
  for (int i = 0; i < 100000; ++i) {
    const double w = (i + 0.5) * std::numbers::pi / 100000;
    all += H2(w);
    if (w <= wc) below += H2(w);
  }
  std::mt19937_64 rng(6);
  const Eigen::VectorXd P = periodogram(make_input(rng, InputKind::kLowPass, 1, N).row(0));
  double measured_below = 0, measured_all = 0;
  for (Eigen::Index k = 1; k < N / 2; ++k) {
    measured_all += P(k);
    if (2.0 * std::numbers::pi * static_cast<double>(k) / static_cast<double>(N) <= wc)
      measured_below += P(k);
  }
  EXPECT_NEAR(measured_below / measured_all, below / all, 0.03);
  EXPECT_GT(lag_correlation(make_input(rng, InputKind::kLowPass, 1, N).row(0), 1), 0.8);
}

TEST(MakeInput, DegenerateLengths) {
  std::mt19937_64 rng(7);
  for (InputKind kind : kAllKinds) {
    EXPECT_EQ(make_input(rng, kind, 2, 0).cols(), 0);
    EXPECT_TRUE(make_input(rng, kind, 2, 1).isZero(0.0)) << to_string(kind);
    EXPECT_EQ(make_input(rng, kind, 0, 10).rows(), 0);
  }
}

TEST(MakeInput, RejectsBadArguments) {
  std::mt19937_64 rng(8);
  EXPECT_THROW(make_input(rng, InputKind::kPrbs, -1, 10), std::invalid_argument);
  EXPECT_THROW(make_input(rng, InputKind::kPrbs, 1, -10), std::invalid_argument);
  InputOptions options;
  options.prbs_hold = 0;
  EXPECT_THROW(make_input(rng, InputKind::kPrbs, 1, 10, options), std::invalid_argument);
  options = {};
  options.multisine_max_lines = 0;
  EXPECT_THROW(make_input(rng, InputKind::kMultisine, 1, 10, options), std::invalid_argument);
  for (double cutoff : {0.0, std::numbers::pi, std::nan("")}) {
    options = {};
    options.low_pass_cutoff_rad = cutoff;
    EXPECT_THROW(make_input(rng, InputKind::kLowPass, 1, 10, options), std::invalid_argument);
  }
  EXPECT_THROW(make_input(rng, static_cast<InputKind>(99), 1, 10), std::invalid_argument);
}

TEST(MakeInput, Names) {
  EXPECT_STREQ(to_string(InputKind::kWhiteGaussian), "white");
  EXPECT_STREQ(to_string(InputKind::kPrbs), "prbs");
  EXPECT_STREQ(to_string(InputKind::kMultisine), "multisine");
  EXPECT_STREQ(to_string(InputKind::kLowPass), "lowpass");
}

}  // namespace
}  // namespace locoid::synthetic
