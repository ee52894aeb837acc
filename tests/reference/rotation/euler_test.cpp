#include "reference/rotation/euler.hpp"

#include <gtest/gtest.h>
#include <rapidcheck/gtest.h>

#include <cmath>
#include <numbers>

#include "reference/rotation/rotation.hpp"
#include "tests/reference/rotation/generators.hpp"

namespace locoid {
namespace {

constexpr double kEulerTol = 1e-13;

// Independent oracle: rotation about a unit axis by Rodrigues' formula.
Eigen::Matrix3d rodrigues(int axis, double angle) {
  return Eigen::AngleAxisd(angle, Eigen::Vector3d::Unit(axis)).toRotationMatrix();
}

class EulerOrderTest : public ::testing::TestWithParam<EulerOrder> {};

TEST_P(EulerOrderTest, MatrixIsTheIntrinsicProduct) {
  const EulerOrder order = GetParam();
  const auto ax = euler_axes(order);
  const EulerAngles e{order, Eigen::Vector3d(0.3, -0.7, 1.1)};
  const Eigen::Matrix3d expected =
      rodrigues(ax[0], 0.3) * rodrigues(ax[1], -0.7) * rodrigues(ax[2], 1.1);
  EXPECT_LT((to_matrix(e) - expected).norm(), kEulerTol) << to_string(order);
}

TEST_P(EulerOrderTest, IdentityGivesZeroAngles) {
  const EulerAngles e = to_euler(Eigen::Matrix3d::Identity(), GetParam());
  EXPECT_LT(e.angles_rad.norm(), kEulerTol) << e.angles_rad.transpose();
}

TEST_P(EulerOrderTest, GimbalLockStillReproducesTheMatrix) {
  const EulerOrder order = GetParam();
  const double lock = is_tait_bryan(order) ? std::numbers::pi / 2 : 0.0;
  for (double beta : {lock, -lock, lock + 1e-13, is_tait_bryan(order) ? lock : std::numbers::pi}) {
    const Eigen::Matrix3d R = to_matrix({order, Eigen::Vector3d(0.4, beta, -0.9)});
    const EulerAngles e = to_euler(R, order);
    EXPECT_LT((to_matrix(e) - R).norm(), kEulerTol) << to_string(order) << " beta " << beta;
  }
}

TEST_P(EulerOrderTest, ClosestBranchFollowsAReference) {
  const EulerOrder order = GetParam();
  // Angles outside the canonical ranges: the closest representative recovers them exactly.
  const Eigen::Vector3d angles(3.0, is_tait_bryan(order) ? 2.0 : -0.5, -4.0);
  const Eigen::Matrix3d R = to_matrix({order, angles});
  const EulerAngles e = to_euler_closest(R, order, angles + Eigen::Vector3d::Constant(0.05));
  EXPECT_LT((e.angles_rad - angles).norm(), 1e-12) << e.angles_rad.transpose();
}

INSTANTIATE_TEST_SUITE_P(AllTwelve,
                         EulerOrderTest,
                         ::testing::ValuesIn(kAllEulerOrders),
                         [](const auto& param_info) {
                           return std::string(to_string(param_info.param));
                         });

TEST(EulerOrder, NamesParseAndAxes) {
  for (EulerOrder o : kAllEulerOrders) {
    EXPECT_EQ(parse_euler_order(to_string(o)), o);
    EXPECT_EQ(euler_order_from_axes(euler_axes(o)), o);
  }
  EXPECT_EQ(parse_euler_order("zxy"), EulerOrder::kZXY);
  EXPECT_FALSE(parse_euler_order("ZZY").has_value());
  EXPECT_FALSE(parse_euler_order("ZX").has_value());
  EXPECT_FALSE(euler_order_from_axes({0, 0, 1}).has_value());
  // BVH "Zrotation Xrotation Yrotation": R = Rz Rx Ry.
  const Eigen::Matrix3d R = to_matrix({EulerOrder::kZXY, Eigen::Vector3d(0.1, 0.2, 0.3)});
  EXPECT_LT((R - rodrigues(2, 0.1) * rodrigues(0, 0.2) * rodrigues(1, 0.3)).norm(), kEulerTol);
}

RC_GTEST_PROP(EulerProperty, EulerMatrixEulerAwayFromGimbalLock, ()) {
  const EulerOrder order = *rc::gen::elementOf(kAllEulerOrders);
  const double margin = 1e-3;
  const double a = test::uniform(-std::numbers::pi + margin, std::numbers::pi),
               c = test::uniform(-std::numbers::pi + margin, std::numbers::pi);
  const double b = is_tait_bryan(order) ? test::uniform(-std::numbers::pi / 2 + margin,
                                                        std::numbers::pi / 2 - margin)
                                        : test::uniform(margin, std::numbers::pi - margin);
  const EulerAngles e{order, Eigen::Vector3d(a, b, c)};
  const EulerAngles back = to_euler(to_matrix(e), order);
  RC_ASSERT(back.order == order);
  RC_ASSERT((back.angles_rad - e.angles_rad).norm() < 1e-9);
}

// Close to (not at) gimbal lock, 1e-9 to 1e-3 rad away, for all 12 orders: the middle angle
// comes back to rounding (it is an atan2 of well-scaled entries), the matrix exactly, and the
// outer angles as well as the conditioning allows: their error grows like eps / distance.
RC_GTEST_PROP(EulerProperty, EulerMatrixEulerNearGimbalLock, ()) {
  const EulerOrder order = *rc::gen::elementOf(kAllEulerOrders);
  const double distance = std::pow(10.0, -test::uniform(3, 9));
  const bool tait_bryan = is_tait_bryan(order);
  const bool upper = *rc::gen::arbitrary<bool>();
  // Tait-Bryan locks at beta = +-pi/2, proper Euler at 0 and pi (beta in [0, pi]).
  const double b =
      tait_bryan ? (upper ? std::numbers::pi / 2 - distance : -std::numbers::pi / 2 + distance)
                 : (upper ? std::numbers::pi - distance : distance);
  const EulerAngles e{order,
                      Eigen::Vector3d(test::uniform(-std::numbers::pi + 1e-3, std::numbers::pi),
                                      b,
                                      test::uniform(-std::numbers::pi + 1e-3, std::numbers::pi))};
  const Eigen::Matrix3d R = to_matrix(e);
  const EulerAngles back = to_euler(R, order);
  RC_ASSERT((to_matrix(back) - R).norm() < 1e-12);
  RC_ASSERT(std::abs(back.angles_rad(1) - b) < 1e-12 / std::sqrt(distance));
  RC_ASSERT((back.angles_rad - e.angles_rad).norm() < 1e-14 / distance);
}

RC_GTEST_PROP(EulerProperty, MatrixEulerMatrixAlways, ()) {
  const EulerOrder order = *rc::gen::elementOf(kAllEulerOrders);
  Eigen::Matrix3d R = to_matrix(test::random_quaternion());
  if (*rc::gen::inRange(0, 4) == 0) {
    // Force (near) gimbal lock.
    const double lock = is_tait_bryan(order) ? std::numbers::pi / 2 : 0.0;
    const double tiny = *rc::gen::element(0.0, 1e-14, 1e-10, 1e-7);
    R = to_matrix(EulerAngles{
        order, Eigen::Vector3d(test::uniform(-3, 3), lock + tiny, test::uniform(-3, 3))});
  }
  const EulerAngles e = to_euler(R, order);
  RC_ASSERT((to_matrix(e) - R).norm() < 1e-12);
  const EulerAngles near = to_euler_closest(
      R, order, Eigen::Vector3d(test::uniform(-9, 9), test::uniform(-9, 9), test::uniform(-9, 9)));
  RC_ASSERT((to_matrix(near) - R).norm() < 1e-11);
}

}  // namespace
}  // namespace locoid
