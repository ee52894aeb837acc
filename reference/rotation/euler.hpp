/// @file
/// Euler angles <-> rotation matrix for all 12 orders, intrinsic, as BVH uses them.
///
/// An order names three axes a b c; the angles (alpha, beta, gamma) belong to them in that order
/// and R = R_a(alpha) R_b(beta) R_c(gamma), acting on column vectors (intrinsic rotations: first
/// about a, then about the rotated b, then the twice rotated c). BVH channel order
/// "Zrotation Xrotation Yrotation" is EulerOrder::kZXY: R = Rz Rx Ry.
/// The order travels with the angles in EulerAngles, so two orders cannot be mixed up.
#pragma once

#include <Eigen/Core>
#include <array>
#include <optional>
#include <string_view>

#include "reference/enum_names.hpp"

namespace locoid {

/// The 6 Tait-Bryan orders (three distinct axes) and the 6 proper Euler orders (a b a).
enum class EulerOrder { kXYZ, kXZY, kYXZ, kYZX, kZXY, kZYX, kXYX, kXZX, kYXY, kYZY, kZXZ, kZYZ };
/// The one spelling of each order (the axes of its rotation channels, as BVH names them).
constexpr std::array<EnumName<EulerOrder>, 12> enum_names(EulerOrder) {
  return {{{EulerOrder::kXYZ, "XYZ"},
           {EulerOrder::kXZY, "XZY"},
           {EulerOrder::kYXZ, "YXZ"},
           {EulerOrder::kYZX, "YZX"},
           {EulerOrder::kZXY, "ZXY"},
           {EulerOrder::kZYX, "ZYX"},
           {EulerOrder::kXYX, "XYX"},
           {EulerOrder::kXZX, "XZX"},
           {EulerOrder::kYXY, "YXY"},
           {EulerOrder::kYZY, "YZY"},
           {EulerOrder::kZXZ, "ZXZ"},
           {EulerOrder::kZYZ, "ZYZ"}}};
}

/// All 12, Tait-Bryan first.
inline constexpr std::array<EulerOrder, 12> kAllEulerOrders = {EulerOrder::kXYZ,
                                                               EulerOrder::kXZY,
                                                               EulerOrder::kYXZ,
                                                               EulerOrder::kYZX,
                                                               EulerOrder::kZXY,
                                                               EulerOrder::kZYX,
                                                               EulerOrder::kXYX,
                                                               EulerOrder::kXZX,
                                                               EulerOrder::kYXY,
                                                               EulerOrder::kYZY,
                                                               EulerOrder::kZXZ,
                                                               EulerOrder::kZYZ};

/// Axis indices (0 = X, 1 = Y, 2 = Z) of the order, first applied (leftmost factor) first.
std::array<int, 3> euler_axes(EulerOrder order);
/// True for the 6 orders with three distinct axes.
bool is_tait_bryan(EulerOrder order);
/// "ZXY" etc.
inline std::string_view to_string(EulerOrder order) { return enum_name(order); }
/// Parses "ZXY" (case-insensitive); nullopt for anything else.
inline std::optional<EulerOrder> parse_euler_order(std::string_view text) {
  return find_enum<EulerOrder>(text, /*ignore_case=*/true);
}
/// The order whose axes are `axes` (each 0..2); nullopt if they form none of the 12.
std::optional<EulerOrder> euler_order_from_axes(const std::array<int, 3>& axes);

/// Three angles in radians bound to their order: angles_rad[i] rotates about euler_axes(order)[i].
struct EulerAngles {
  EulerOrder order = EulerOrder::kZXY;
  Eigen::Vector3d angles_rad = Eigen::Vector3d::Zero();
};

/// Elementary rotation about axis 0/1/2 by angle_rad.
Eigen::Matrix3d axis_rotation(int axis, double angle_rad);

/// R = R_a(alpha) R_b(beta) R_c(gamma).
Eigen::Matrix3d to_matrix(const EulerAngles& e);

/// The angles of R in `order`, with alpha, gamma in (-pi, pi] and beta in [-pi/2, pi/2]
/// (Tait-Bryan) or [0, pi] (proper). All angles come from atan2.
/// At gimbal lock (cos beta = 0 for Tait-Bryan, sin beta = 0 for proper; detected when the
/// entries that carry it are at rounding level, |cos beta| or |sin beta| <= 4 eps) only
/// alpha + gamma or alpha - gamma is defined: gamma = 0 is chosen. Above 4 eps the angles are
/// still determined (to ~eps / cos beta), so they are returned as computed rather than snapped.
/// to_matrix of the result reproduces R to machine precision in every case. Precondition: R is a
/// rotation (not checked here; see is_rotation).
EulerAngles to_euler(const Eigen::Matrix3d& R, EulerOrder order);

/// Of all angle triples of `order` that give R (the two branches, each angle shifted by 2 pi k),
/// the one closest (Euclidean) to `reference_rad`: for continuous Euler curves along a motion.
EulerAngles to_euler_closest(const Eigen::Matrix3d& R,
                             EulerOrder order,
                             const Eigen::Vector3d& reference_rad);

}  // namespace locoid
