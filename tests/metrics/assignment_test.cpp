#include "metrics/detail/assignment.hpp"

#include <gtest/gtest.h>
#include <rapidcheck/gtest.h>

#include <algorithm>
#include <numeric>
#include <stdexcept>
#include <vector>

namespace locoid::metrics::detail {
namespace {

/// Slow but obviously correct: every injection of rows into columns.
double brute_force_bottleneck(const Eigen::MatrixXd& cost) {
  std::vector<Eigen::Index> cols(static_cast<std::size_t>(cost.cols()));
  std::iota(cols.begin(), cols.end(), 0);
  double best = std::numeric_limits<double>::infinity();
  do {  // permutations of all columns; the first `rows` of each is an injection
    double worst = 0;
    for (Eigen::Index r = 0; r < cost.rows(); ++r)
      worst = std::max(worst, cost(r, cols[static_cast<std::size_t>(r)]));
    best = std::min(best, worst);
  } while (std::next_permutation(cols.begin(), cols.end()));
  return cost.rows() == 0 ? 0.0 : best;
}

TEST(BottleneckAssignment, MinimisesTheMaximumNotTheSum) {
  // Row 0 costs {0, 9}, row 1 costs {2, 10}. The minimum-sum (Hungarian) assignment {0->0, 1->1}
  // pays 0 + 10 = 10 with a maximum of 10; the bottleneck one {0->1, 1->0} pays 9 + 2 = 11 but
  // its maximum is 9.
  Eigen::MatrixXd cost(2, 2);
  // clang-format off
  cost << 0,  9,
          2, 10;
  // clang-format on
  std::vector<Eigen::Index> match;
  EXPECT_EQ(bottleneck_assignment(cost, &match), 9.0);
  EXPECT_EQ(match, (std::vector<Eigen::Index>{1, 0}));
}

TEST(BottleneckAssignment, RectangularAndEmpty) {
  Eigen::MatrixXd cost(1, 3);
  cost << 5, 1, 3;
  std::vector<Eigen::Index> match;
  EXPECT_EQ(bottleneck_assignment(cost, &match), 1.0);
  EXPECT_EQ(match, (std::vector<Eigen::Index>{1}));
  EXPECT_EQ(bottleneck_assignment(Eigen::MatrixXd(0, 4)), 0.0);
  EXPECT_THROW(bottleneck_assignment(Eigen::MatrixXd::Zero(3, 2)), std::invalid_argument);
  EXPECT_THROW(bottleneck_assignment(-Eigen::MatrixXd::Ones(2, 2)), std::invalid_argument);
}

TEST(BottleneckAssignment, LargeIsFast) {
  // 40 x 40 with the optimum known: a shuffled diagonal of small costs in a sea of ones.
  const Eigen::Index n = 40;
  Eigen::MatrixXd cost = Eigen::MatrixXd::Ones(n, n);
  for (Eigen::Index i = 0; i < n; ++i) cost(i, (7 * i + 3) % n) = 0.001 * static_cast<double>(i);
  std::vector<Eigen::Index> match;
  EXPECT_DOUBLE_EQ(bottleneck_assignment(cost, &match), 0.039);
  for (Eigen::Index i = 0; i < n; ++i)
    EXPECT_EQ(match[static_cast<std::size_t>(i)], (7 * i + 3) % n);
}

RC_GTEST_PROP(BottleneckAssignmentProperty, EqualsBruteForce, ()) {
  const auto rows = *rc::gen::inRange<Eigen::Index>(0, 6);
  const auto cols = *rc::gen::inRange<Eigen::Index>(std::max<Eigen::Index>(rows, 1), 7);
  Eigen::MatrixXd cost(rows, cols);
  for (Eigen::Index j = 0; j < cols; ++j)
    for (Eigen::Index i = 0; i < rows; ++i) cost(i, j) = *rc::gen::inRange(0, 20);  // with ties
  std::vector<Eigen::Index> match;
  const double value = bottleneck_assignment(cost, &match);
  RC_ASSERT(value == brute_force_bottleneck(cost));
  std::vector<Eigen::Index> used = match;
  std::sort(used.begin(), used.end());
  RC_ASSERT(std::adjacent_find(used.begin(), used.end()) == used.end());  // one to one
  for (Eigen::Index i = 0; i < rows; ++i)
    RC_ASSERT(cost(i, match[static_cast<std::size_t>(i)]) <= value);
}

}  // namespace
}  // namespace locoid::metrics::detail
