// The exact QPs of constraint generation (reference/ident/detail/least_distance.hpp): NNLS and
// least distance on problems with closed-form answers, and their optimality (KKT) conditions on
// random ones.
#include "reference/ident/detail/least_distance.hpp"

#include <gtest/gtest.h>
#include <rapidcheck.h>
#include <rapidcheck/gtest.h>

#include <random>

namespace locoid::detail {
namespace {

TEST(LeastDistance, AHalfSpaceGivesItsFootPoint) {
  // x1 + x2 >= 1: the point of the line nearest the origin, (1/2, 1/2).
  Eigen::MatrixXd G(1, 2);
  G << 1, 1;
  const auto x = least_distance(G, Eigen::VectorXd::Ones(1));
  ASSERT_TRUE(x.has_value());
  // 1e-15: a few rounding errors of the 2 x 1 least squares.
  EXPECT_NEAR(x->x(0), 0.5, 1e-15);
  EXPECT_NEAR(x->x(1), 0.5, 1e-15);
}

TEST(LeastDistance, AConstraintTheOriginMeetsIsInactive) {
  // x1 >= -1 and x2 <= 3 hold at 0: the answer is 0 itself.
  Eigen::MatrixXd G(2, 2);
  G << 1, 0, 0, -1;
  Eigen::VectorXd h(2);
  h << -1, -3;
  const auto x = least_distance(G, h);
  ASSERT_TRUE(x.has_value());
  EXPECT_EQ(x->x.norm(), 0.0);
}

TEST(LeastDistance, TwoActiveConstraintsMeetAtTheirCorner) {
  // x1 >= 2 and x2 >= 1 (and the slack x1 + x2 >= 0): the corner (2, 1).
  Eigen::MatrixXd G(3, 2);
  G << 1, 0, 0, 1, 1, 1;
  Eigen::VectorXd h(3);
  h << 2, 1, 0;
  const auto x = least_distance(G, h);
  ASSERT_TRUE(x.has_value());
  EXPECT_NEAR((x->x - Eigen::Vector2d(2, 1)).norm(), 0.0, 1e-14);
}

TEST(LeastDistance, IncompatibleConstraintsGiveNothing) {
  // x >= 1 and -x >= 0.
  Eigen::MatrixXd G(2, 1);
  G << 1, -1;
  Eigen::VectorXd h(2);
  h << 1, 0;
  EXPECT_FALSE(least_distance(G, h).has_value());
}

TEST(NonNegativeLeastSquares, AnUnconstrainedMinimumInsideTheOrthantIsKept) {
  Eigen::MatrixXd E(3, 2);
  E << 1, 0, 0, 1, 1, 1;
  const Eigen::Vector2d u_true(0.7, 0.2);
  const NonNegativeLeastSquares r = nonnegative_least_squares(E, E * u_true);
  ASSERT_TRUE(r.converged);
  EXPECT_NEAR((r.u - u_true).norm(), 0.0, 1e-14);
}

// For random E and f, the NNLS answer meets the optimality conditions: u >= 0, the gradient
// w = E^T (f - E u) <= 0 where u = 0 and = 0 where u > 0; and least distance's x is feasible with
// ||x|| no larger than any feasible point's we sample along the segment to a feasible point.
RC_GTEST_PROP(NonNegativeLeastSquares, MeetsItsOptimalityConditions, ()) {
  const int m = *rc::gen::inRange(1, 12), c = *rc::gen::inRange(1, 10);
  std::mt19937_64 rng(*rc::gen::arbitrary<std::uint32_t>());
  std::normal_distribution<double> normal;
  Eigen::MatrixXd E(m, c);
  for (Eigen::Index k = 0; k < E.size(); ++k) E.data()[k] = normal(rng);
  Eigen::VectorXd f(m);
  for (Eigen::Index k = 0; k < m; ++k) f(k) = normal(rng);
  const NonNegativeLeastSquares r = nonnegative_least_squares(E, f);
  RC_ASSERT(r.converged);
  RC_ASSERT(r.u.minCoeff() >= 0.0);
  const Eigen::VectorXd w = E.transpose() * (f - E * r.u);
  // 1e-10: the gradient's rounding, a few hundred eps of ||E|| ||f|| at these sizes.
  const double tol = 1e-10 * (1 + E.norm() * f.norm());
  for (Eigen::Index j = 0; j < c; ++j) {
    RC_ASSERT(w(j) <= tol);
    if (r.u(j) > 0) RC_ASSERT(std::abs(w(j)) <= tol);
  }
}

RC_GTEST_PROP(LeastDistance, IsFeasibleAndNoFartherThanTheFeasiblePointsOfASegment, ()) {
  const int d = *rc::gen::inRange(1, 8), c = *rc::gen::inRange(1, 8);
  std::mt19937_64 rng(*rc::gen::arbitrary<std::uint32_t>());
  std::normal_distribution<double> normal;
  Eigen::MatrixXd G(c, d);
  for (Eigen::Index k = 0; k < G.size(); ++k) G.data()[k] = normal(rng);
  // h from a known feasible point x_f, with slack: the constraints are compatible.
  Eigen::VectorXd x_f(d);
  for (Eigen::Index k = 0; k < d; ++k) x_f(k) = 2 * normal(rng);
  Eigen::VectorXd h = G * x_f;
  for (Eigen::Index k = 0; k < c; ++k) h(k) -= std::abs(normal(rng));
  const auto x = least_distance(G, h);
  RC_ASSERT(x.has_value());
  // 1e-9: rounding of the NNLS solve, relative to the data's size.
  const double tol = 1e-9 * (1 + G.norm() * (1 + x_f.norm()));
  RC_ASSERT(((G * x->x - h).array() >= -tol).all());
  for (double t : {0.0, 0.25, 0.5, 0.75, 1.0}) {
    const Eigen::VectorXd y = t * x_f + (1 - t) * x->x;
    if (((G * y - h).array() >= 0).all()) RC_ASSERT(x->x.norm() <= y.norm() + tol);
  }
}

}  // namespace
}  // namespace locoid::detail
