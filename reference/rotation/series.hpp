/// @file
/// Rotation time series: quaternion sign continuity and exp-map unwrapping, so that a smooth
/// rotation sequence gives a continuous exp-map signal (../shared/DESIGN.md section 2.5) for the
/// linear models, with no sign flips and no 2 pi jumps.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <span>
#include <vector>

namespace locoid {

/// Flips q[t] (q -> -q, the same rotation) whenever its dot product with q[t-1] (already made
/// continuous) is negative. q[0] is left as it is.
void make_sign_continuous(std::span<Eigen::Quaterniond> q);

/// The exp-map vector equivalent to v that is closest to `previous`. The vectors that give the
/// same rotation as v = v_hat theta are v_hat (theta + 2 pi k) and -v_hat (2 pi k - theta), k in Z
/// (one set: a line through the origin, spaced 2 pi); the closest point of that set to
/// `previous` is returned. For v = 0 (identity) the set is every sphere |v| = 2 pi k, and the
/// point previous_hat * 2 pi k nearest `previous` is returned.
Eigen::Vector3d unwrap_exp_map(const Eigen::Vector3d& v, const Eigen::Vector3d& previous);

/// exp-map signal of a rotation sequence: log_map (eq. 4) of each frame, then unwrapped frame by
/// frame against the previous result. Frame 0 has |v| <= pi. Between frames t and t+1, the
/// jump |v[t+1] - v[t]| is at most kappa * geodesic step, kappa = phi / (2 sin(phi / 2)) for
/// the largest |v| phi along the step (kappa = 1 at the identity, pi/2 at |v| = pi); it grows
/// without bound as |v| nears 2 pi, where the exp-map is singular.
std::vector<Eigen::Vector3d> exp_map_series(std::span<const Eigen::Quaterniond> q);

}  // namespace locoid
