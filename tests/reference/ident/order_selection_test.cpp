// Order selection (reference/ident/order_selection.hpp) on singular-value sequences whose answer
// follows from the rules by hand, without an identification around them.
#include "reference/ident/order_selection.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

namespace locoid {
namespace {

Eigen::VectorXd values(const std::vector<double>& v) {
  return Eigen::Map<const Eigen::VectorXd>(v.data(), static_cast<Eigen::Index>(v.size()));
}

// L32 of s = 10 block rows, p = 4 outputs, m = 4 inputs: 40 x 80 (beta = 0.5,
// omega(0.5) = 0.07 - 0.2375 + 0.91 + 1.43 = 2.1725), a = 40 singular values, jump
// 1 + 8 * 40^(-2/3) = 1.684.
constexpr Eigen::Index kRows = 40, kCols = 80;

// `signal` values above a bulk of 40 - signal.size() values spread geometrically from `low` up
// to `high` (a ratio per step far below the jump).
Eigen::VectorXd signal_over_bulk(const std::vector<double>& signal, double low, double high) {
  std::vector<double> v = signal;
  const int bulk = 40 - static_cast<int>(signal.size());
  for (int k = 0; k < bulk; ++k) v.push_back(high * std::pow(low / high, k / (bulk - 1.0)));
  return values(v);
}

TEST(ChooseOrder, ExactDataTakeTheNumericalRank) {
  // A cliff of 12 decades at rounding level: rank 3 under both rules.
  const Eigen::VectorXd s = values({10, 5, 2, 2e-12, 1e-12, 5e-13, 1e-13, 1e-14});
  EXPECT_EQ(choose_order(s, 8, 16, 10, OrderRule::kNoiseFloor), 3);
  EXPECT_EQ(choose_order(s, 8, 16, 10, OrderRule::kLargestGap), 3);
  // Exact zeros count as rounding level.
  EXPECT_EQ(choose_order(values({3, 2, 0, 0}), 4, 8, 4, OrderRule::kNoiseFloor), 2);
}

TEST(ChooseOrder, ACliffAboveRoundingLevelIsNotExactRank) {
  // sigma_3 / sigma_1 = 1e-7 > 1e-9: noisy data, so the noise-floor rule decides. The bulk
  // 1e-7 .. 5e-8 has median ~7.4e-8 and tau ~1.6e-7; the first jump above tau ends it at 3.
  const Eigen::VectorXd s = signal_over_bulk({10, 5, 2}, 5e-8, 1e-7);
  EXPECT_EQ(choose_order(s, kRows, kCols, 20, OrderRule::kNoiseFloor), 3);
}

TEST(ChooseOrder, NoiseFloorEndsAtTheJumpAboveTheBulk) {
  // Bulk 0.5 .. 1 (median sigma_19 ~0.74, tau ~1.61); signal 100, 50, 20, 10: 10 / 1 > 1.684 -> n
  // = 4.
  const Eigen::VectorXd s = signal_over_bulk({100, 50, 20, 10}, 0.5, 1.0);
  EXPECT_EQ(choose_order(s, kRows, kCols, 20, OrderRule::kNoiseFloor), 4);
}

TEST(ChooseOrder, StretchedBulkAboveTheThresholdIsStillBulk) {
  // Heteroscedastic noise: the bulk runs 0.5 .. 4 (median sigma_19 ~1.64, tau ~3.56), so its
  // top values exceed tau; #{sigma > tau} would say 6, the jump test says 4.
  const Eigen::VectorXd s = signal_over_bulk({100, 50, 20, 10}, 0.5, 4.0);
  const double median_estimate = s(19);
  ASSERT_GT(s(4), 2.1725 * median_estimate) << "the test needs bulk values above tau";
  EXPECT_EQ(choose_order(s, kRows, kCols, 20, OrderRule::kNoiseFloor), 4);
}

TEST(ChooseOrder, WithoutAJumpTheThresholdCounts) {
  // sigma_i = 1.2^-i, i = 0..39: no step reaches 1.684. The median (the 21st smallest) is
  // sigma_19, tau = 2.1725 sigma_19, and sigma_i > tau <=> 19 - i > log(2.1725) / log(1.2) = 4.26
  // <=> i <= 14: n = 15.
  std::vector<double> v;
  for (int i = 0; i < 40; ++i) v.push_back(std::pow(1.2, -i));
  EXPECT_EQ(choose_order(values(v), kRows, kCols, 30, OrderRule::kNoiseFloor), 15);
}

TEST(ChooseOrder, LargestGapIsSlicotsRule) {
  // Gaps in log10: 0.30, 1.60, 0.30, 0.10 -> n = 2 (IB01AD with TOL < 0).
  const Eigen::VectorXd s = values({8, 4, 0.1, 0.05, 0.04});
  EXPECT_EQ(choose_order(s, 5, 10, 4, OrderRule::kLargestGap), 2);
  // It ignores the noise bulk: the largest gap wins even where the noise-floor rule sees a
  // jump above the bulk. Bulk 0.01 .. 0.02: gaps 0.30, 1.60, 0.70 -> 2 against 3.
  const Eigen::VectorXd over_bulk = signal_over_bulk({8, 4, 0.1}, 0.01, 0.02);
  EXPECT_EQ(choose_order(over_bulk, kRows, kCols, 20, OrderRule::kLargestGap), 2);
  EXPECT_EQ(choose_order(over_bulk, kRows, kCols, 20, OrderRule::kNoiseFloor), 3);
}

// IB01OD scans the gaps among the first s singular values only (s = max_order + 1), whatever
// follows: a larger gap further down is never seen (once it picked 19 where SLICOT picks 2).
TEST(ChooseOrder, LargestGapScansTheFirstSValuesOnly) {
  // s = 4: gaps 1.0, 0.046, 0.051 among the first four; the 5.9 decades after the fourth do not
  // count -> n = 1 (scanning all values would pick 4 and clamp it to 3).
  const Eigen::VectorXd s = values({10, 1, 0.9, 0.8, 1e-6, 1e-7});
  EXPECT_EQ(choose_order(s, 6, 12, 3, OrderRule::kLargestGap), 1);
  // No positive gap among the first s: IB01OD keeps n = s, which is clamped to s - 1.
  EXPECT_EQ(choose_order(values({2, 2, 2, 2, 1e-9}), 5, 10, 3, OrderRule::kLargestGap), 3);
  // An exact zero ends the scan; with no positive gap before it n is the index before the zero.
  EXPECT_EQ(choose_order(values({5, 5, 0, 0, 0}), 5, 10, 4, OrderRule::kLargestGap), 2);
  // A zero after a positive gap keeps that gap's order.
  EXPECT_EQ(choose_order(values({5, 2, 2, 0, 0}), 5, 10, 4, OrderRule::kLargestGap), 1);
  // Equal gaps: the first one (strict >, as IB01OD).
  EXPECT_EQ(choose_order(values({100, 10, 1, 0.5}), 4, 8, 3, OrderRule::kLargestGap), 1);
}

TEST(ChooseOrder, ResultIsClampedToOneAndTheMaximum) {
  const Eigen::VectorXd exact = values({10, 5, 2, 1e-13, 1e-14});
  EXPECT_EQ(choose_order(exact, 5, 10, 2, OrderRule::kNoiseFloor), 2);
  EXPECT_EQ(choose_order(exact, 5, 10, 2, OrderRule::kLargestGap), 2);
  EXPECT_EQ(choose_order(Eigen::VectorXd(0), 5, 10, 4, OrderRule::kNoiseFloor), 1);
  EXPECT_EQ(choose_order(exact, 5, 10, 0, OrderRule::kNoiseFloor), 1);
  // All zero (no information): at least order 1.
  EXPECT_EQ(choose_order(Eigen::VectorXd::Zero(6), 6, 12, 4, OrderRule::kNoiseFloor), 1);
  EXPECT_EQ(choose_order(Eigen::VectorXd::Zero(6), 6, 12, 4, OrderRule::kLargestGap), 1);
}

}  // namespace
}  // namespace locoid
