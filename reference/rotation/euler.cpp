#include "reference/rotation/euler.hpp"

#include <cctype>
#include <cmath>
#include <limits>
#include <numbers>

namespace locoid {

namespace {
// Below this cos(beta) (Tait-Bryan) or sin(beta) (proper) alpha is chosen as if gamma = 0. The
// general formula is used above it: alpha then has an error ~eps / cos(beta), but that error
// enters R only multiplied by cos(beta), and beta, gamma come from the residual, so R is
// reproduced to ~eps either way.
constexpr double kGimbalTol = 4 * std::numeric_limits<double>::epsilon();

struct OrderInfo {
  EulerOrder order;
  std::array<int, 3> axes;
};
constexpr std::array<OrderInfo, 12> kOrders = {{
    {EulerOrder::kXYZ, {0, 1, 2}},
    {EulerOrder::kXZY, {0, 2, 1}},
    {EulerOrder::kYXZ, {1, 0, 2}},
    {EulerOrder::kYZX, {1, 2, 0}},
    {EulerOrder::kZXY, {2, 0, 1}},
    {EulerOrder::kZYX, {2, 1, 0}},
    {EulerOrder::kXYX, {0, 1, 0}},
    {EulerOrder::kXZX, {0, 2, 0}},
    {EulerOrder::kYXY, {1, 0, 1}},
    {EulerOrder::kYZY, {1, 2, 1}},
    {EulerOrder::kZXZ, {2, 0, 2}},
    {EulerOrder::kZYZ, {2, 1, 2}},
}};

const OrderInfo& info(EulerOrder order) { return kOrders[static_cast<std::size_t>(order)]; }

// Wraps to (-pi, pi].
double wrap(double a) {
  double r = std::remainder(a, 2 * std::numbers::pi);
  if (r <= -std::numbers::pi) r += 2 * std::numbers::pi;
  return r;
}

// a + 2 pi k closest to ref.
double nearest_equivalent(double a, double ref) {
  return a + 2 * std::numbers::pi * std::round((ref - a) / (2 * std::numbers::pi));
}
}  // namespace

std::array<int, 3> euler_axes(EulerOrder order) { return info(order).axes; }

bool is_tait_bryan(EulerOrder order) {
  const auto& a = info(order).axes;
  return a[0] != a[2];
}

std::optional<EulerOrder> euler_order_from_axes(const std::array<int, 3>& axes) {
  for (const auto& o : kOrders)
    if (o.axes == axes) return o.order;
  return std::nullopt;
}

Eigen::Matrix3d axis_rotation(int axis, double angle_rad) {
  const double c = std::cos(angle_rad), s = std::sin(angle_rad);
  Eigen::Matrix3d R = Eigen::Matrix3d::Identity();
  const int i = (axis + 1) % 3, j = (axis + 2) % 3;
  R(i, i) = c;
  R(i, j) = -s;
  R(j, i) = s;
  R(j, j) = c;
  return R;
}

Eigen::Matrix3d to_matrix(const EulerAngles& e) {
  const auto& a = info(e.order).axes;
  return axis_rotation(a[0], e.angles_rad[0]) * axis_rotation(a[1], e.angles_rad[1]) *
         axis_rotation(a[2], e.angles_rad[2]);
}

EulerAngles to_euler(const Eigen::Matrix3d& R, EulerOrder order) {
  const auto& ax = info(order).axes;
  const int i = ax[0], j = ax[1];
  const int k = 3 - i - j;  // the axis not in {i, j}
  // s = +1 when (i, j, k) is a cyclic permutation of (0, 1, 2).
  const double s = ((j - i + 3) % 3 == 1) ? 1.0 : -1.0;
  // Stage 1: alpha from R. Stage 2: beta and gamma from M = R_i(alpha)^T R, which is exactly
  // R_j(beta) R_k(gamma) (or R_j(beta) R_i(gamma)) whatever alpha is, so the result reproduces R
  // to machine precision even at and near gimbal lock.
  double a;
  if (is_tait_bryan(order)) {
    // R(k,k) = cos a cos b, R(j,k) = -s sin a cos b; cos b = |(R(i,i), R(i,j))|.
    const bool locked = std::hypot(R(i, i), R(i, j)) <= kGimbalTol;
    // At gimbal lock choose gamma = 0: column j of R is then R_i(a) e_j = (cos a, s sin a) in (j,
    // k).
    a = locked ? std::atan2(s * R(k, j), R(j, j)) : std::atan2(-s * R(j, k), R(k, k));
  } else {
    // R(j,i) = sin a sin b, R(k,i) = -s cos a sin b; sin b = |(R(i,j), R(i,k))|.
    const bool locked = std::hypot(R(i, j), R(i, k)) <= kGimbalTol;
    a = locked ? std::atan2(s * R(k, j), R(j, j)) : std::atan2(R(j, i), -s * R(k, i));
  }
  const Eigen::Matrix3d M = axis_rotation(i, a).transpose() * R;
  double b, c;
  if (is_tait_bryan(order)) {
    // M = R_j(b) R_k(c): M e_k = R_j(b) e_k, so M(i,k) = s sin b, M(k,k) = cos b;
    // row j of M is row j of R_k(c): M(j,j) = cos c, M(j,i) = s sin c.
    b = std::atan2(s * M(i, k), M(k, k));
    c = std::atan2(s * M(j, i), M(j, j));
  } else {
    // M = R_j(b) R_i(c): M e_i = R_j(b) e_i, so M(i,i) = cos b, M(k,i) = -s sin b;
    // row j of M is row j of R_i(c): M(j,j) = cos c, M(j,k) = -s sin c.
    b = std::atan2(-s * M(k, i), M(i, i));
    c = std::atan2(-s * M(j, k), M(j, j));
  }
  return {order, Eigen::Vector3d(wrap(a), b, wrap(c))};
}

EulerAngles to_euler_closest(const Eigen::Matrix3d& R,
                             EulerOrder order,
                             const Eigen::Vector3d& reference_rad) {
  const EulerAngles first = to_euler(R, order);
  const Eigen::Vector3d& p = first.angles_rad;
  // The other branch: (a + pi, pi - b, c + pi) for Tait-Bryan, (a + pi, -b, c + pi) for proper.
  const Eigen::Vector3d q(p[0] + std::numbers::pi,
                          is_tait_bryan(order) ? std::numbers::pi - p[1] : -p[1],
                          p[2] + std::numbers::pi);
  Eigen::Vector3d best;
  double best_d = INFINITY;
  for (const Eigen::Vector3d& cand : {p, q}) {
    Eigen::Vector3d shifted;
    for (int n = 0; n < 3; ++n) shifted[n] = nearest_equivalent(cand[n], reference_rad[n]);
    const double d = (shifted - reference_rad).squaredNorm();
    if (d < best_d) {
      best_d = d;
      best = shifted;
    }
  }
  return {order, best};
}

}  // namespace locoid
