// rapidcheck generators shared by the rotation tests.
#pragma once

#include <rapidcheck.h>

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cmath>
#include <numbers>

namespace locoid::test {

inline double uniform(double lo, double hi) {
  const int n = *rc::gen::inRange(0, 1 << 30);
  return lo + (hi - lo) * (static_cast<double>(n) / static_cast<double>(1 << 30));
}

/// A uniformly random direction.
inline Eigen::Vector3d random_axis() {
  const double z = uniform(-1, 1), phi = uniform(0, 2 * std::numbers::pi);
  const double r = std::sqrt(std::max(0.0, 1 - z * z));
  return Eigen::Vector3d(r * std::cos(phi), r * std::sin(phi), z);
}

/// An exp-map vector with |v| in [lo, hi).
inline Eigen::Vector3d random_exp_map(double lo, double hi) {
  return uniform(lo, hi) * random_axis();
}

/// A random unit quaternion of either sign (angle uniform in [0, 2 pi), axis uniform). No
/// rejection loop: rapidcheck may shrink every draw to its lower bound.
inline Eigen::Quaterniond random_quaternion() {
  const Eigen::Vector3d axis = random_axis();
  const double half = uniform(0, std::numbers::pi);
  const double sign = *rc::gen::arbitrary<bool>() ? 1.0 : -1.0;
  return Eigen::Quaterniond(sign * std::cos(half),
                            sign * std::sin(half) * axis.x(),
                            sign * std::sin(half) * axis.y(),
                            sign * std::sin(half) * axis.z());
}

}  // namespace locoid::test
