/// @file
/// The exponential map R^3 -> S^3 (unit quaternions) and its log, the paper's eqs. 3 and 4
/// (Suleiman et al., section II-B; Grassia 1998), quaternion <-> matrix and the geodesic angle.
///
/// Conventions (docs/rotation_bvh.md): rotations act on column vectors, p_parent = parent_R_child *
/// p_child. Raw quaternion coefficients that cross an API are ordered wxyz (Eigen's constructor
/// order, not its storage order). Angles are in radians unless a name says `_deg`.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cmath>
#include <limits>
#include <numbers>

namespace locoid {

namespace detail {
/// Below this angle the exp/log use Taylor series instead of sin(t)/t; the series are exact to
/// machine precision there (the next omitted term is below eps * 1e-3).
template <typename Scalar>
constexpr Scalar kTaylorAngle = sizeof(Scalar) >= 8 ? Scalar(1e-3) : Scalar(5e-2);
}  // namespace detail

/// Exponential map, eq. 3: v = theta * axis  ->  q = (cos(theta/2), sin(theta/2) * axis), unit
/// quaternion. Any v in R^3 is accepted (|v| > pi wraps around; exp(v) and exp(v') for
/// v' = v_hat (theta - 2 pi) are the same rotation with opposite quaternion sign).
/// Near theta = 0, sin(theta/2)/theta is replaced by its Taylor series 1/2 - theta^2/48 +
/// theta^4/3840, so exp is exact to machine precision at and around 0.
template <typename Scalar>
Eigen::Quaternion<Scalar> exp_map(const Eigen::Matrix<Scalar, 3, 1>& v) {
  const Scalar theta2 = v.squaredNorm();
  const Scalar theta = std::sqrt(theta2);
  Scalar w, k;  // q = (w, k * v)
  if (theta < detail::kTaylorAngle<Scalar>) {
    w = Scalar(1) - theta2 / Scalar(8) + theta2 * theta2 / Scalar(384);
    k = Scalar(0.5) - theta2 / Scalar(48) + theta2 * theta2 / Scalar(3840);
  } else {
    w = std::cos(theta / Scalar(2));
    k = std::sin(theta / Scalar(2)) / theta;
  }
  return Eigen::Quaternion<Scalar>(w, k * v.x(), k * v.y(), k * v.z());
}

/// Log map, eq. 4: q -> v = 2 atan2(|q_vec|, q_w) * q_vec / |q_vec|, with |v| in [0, pi].
/// Precondition: q is a unit quaternion (|q| = 1 within 1e-6; not checked, q is normalised first).
/// q and -q give the same v (the sign with q_w >= 0 is used). The angle comes from atan2, not
/// acos, so it stays exact near pi. Near 0, 2 atan2(s, w)/s is replaced by its Taylor series.
/// At pi (q_w = 0 within 4 eps) both v and -v are valid; the one whose first non-zero component is
/// positive is returned (a consistent choice).
template <typename Scalar>
Eigen::Matrix<Scalar, 3, 1> log_map(const Eigen::Quaternion<Scalar>& q_in) {
  Eigen::Quaternion<Scalar> q = q_in.normalized();
  if (q.w() < Scalar(0)) q.coeffs() = -q.coeffs();
  Eigen::Matrix<Scalar, 3, 1> u = q.vec();
  const Scalar s = u.norm();
  const Scalar w = q.w();
  if (s < detail::kTaylorAngle<Scalar> / Scalar(2)) {
    // 2 atan(s / w) / s = (2 / w) (1 - r^2 / 3 + r^4 / 5), r = s / w, w ~ 1 here.
    const Scalar r2 = (s / w) * (s / w);
    return (Scalar(2) / w) * (Scalar(1) - r2 / Scalar(3) + r2 * r2 / Scalar(5)) * u;
  }
  if (w <= Scalar(4) * std::numeric_limits<Scalar>::epsilon()) {
    // theta = pi to machine precision (exp_map(pi * axis) has w = cos(pi / 2) ~ 6e-17, not 0):
    // canonical sign, first non-zero component positive. The rotation moves by at most 8 eps.
    for (int i = 0; i < 3; ++i) {
      if (u[i] != Scalar(0)) {
        if (u[i] < Scalar(0)) u = -u;
        break;
      }
    }
  }
  return (Scalar(2) * std::atan2(s, w) / s) * u;
}

/// Grassia's reparameterisation: the vector v_hat (theta - 2 pi k) closest to the origin, which
/// represents the same rotation and has |v| <= pi (Grassia 1998, section 4.1). v = 0 stays 0.
template <typename Scalar>
Eigen::Matrix<Scalar, 3, 1> reparameterize_exp_map(const Eigen::Matrix<Scalar, 3, 1>& v) {
  const Scalar theta = v.norm();
  const Scalar two_pi = Scalar(2) * std::numbers::pi_v<Scalar>;
  if (theta <= std::numbers::pi_v<Scalar>) return v;
  const Scalar k = std::round(theta / two_pi);
  return ((theta - k * two_pi) / theta) * v;
}

/// Geodesic angle in [0, pi] between two rotations: the angle of a^-1 b, computed as
/// 2 atan2(|vec|, |w|) (not acos, which loses half the digits near 0 and pi). Sign-blind: the
/// distance between q and -q is 0. A metric on SO(3).
template <typename Scalar>
Scalar geodesic_angle(const Eigen::Quaternion<Scalar>& a, const Eigen::Quaternion<Scalar>& b) {
  const Eigen::Quaternion<Scalar> d = a.normalized().conjugate() * b.normalized();
  return Scalar(2) * std::atan2(d.vec().norm(), std::abs(d.w()));
}

/// Rotation matrix of a unit quaternion (q is normalised first).
Eigen::Matrix3d to_matrix(const Eigen::Quaterniond& q);

/// Unit quaternion of a rotation matrix, with w >= 0 (Shepperd's method, via Eigen).
/// Throws std::invalid_argument unless R is orthonormal with det +1 within 1e-6.
Eigen::Quaterniond to_quaternion(const Eigen::Matrix3d& R);

/// Geodesic angle between two rotation matrices (see the quaternion overload).
/// Throws std::invalid_argument unless both are rotations (within 1e-6).
double geodesic_angle(const Eigen::Matrix3d& a_R, const Eigen::Matrix3d& b_R);

/// True when R R^T = I and det R = 1 within `tol`.
bool is_rotation(const Eigen::Matrix3d& R, double tol = 1e-6);

/// Quaternion from raw coefficients in wxyz order.
inline Eigen::Quaterniond quaternion_wxyz(const Eigen::Vector4d& wxyz) {
  return Eigen::Quaterniond(wxyz[0], wxyz[1], wxyz[2], wxyz[3]);
}
/// Raw coefficients in wxyz order.
inline Eigen::Vector4d to_wxyz(const Eigen::Quaterniond& q) {
  return Eigen::Vector4d(q.w(), q.x(), q.y(), q.z());
}

}  // namespace locoid
