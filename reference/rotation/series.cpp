#include "reference/rotation/series.hpp"

#include <cmath>
#include <numbers>

#include "reference/rotation/rotation.hpp"

namespace locoid {

namespace {
constexpr double kTwoPi = 2 * std::numbers::pi;
}

void make_sign_continuous(std::span<Eigen::Quaterniond> q) {
  for (std::size_t t = 1; t < q.size(); ++t)
    if (q[t].coeffs().dot(q[t - 1].coeffs()) < 0) q[t].coeffs() = -q[t].coeffs();
}

Eigen::Vector3d unwrap_exp_map(const Eigen::Vector3d& v, const Eigen::Vector3d& previous) {
  const double theta = v.norm();
  if (theta == 0.0) {
    const double r = previous.norm();
    if (r == 0.0) return v;
    const double k = std::round(r / kTwoPi);
    return (k * kTwoPi / r) * previous;
  }
  const Eigen::Vector3d axis = v / theta;
  // |axis phi - previous|^2 is smallest at phi = axis . previous; phi = theta + 2 pi k.
  const double k = std::round((axis.dot(previous) - theta) / kTwoPi);
  return (theta + k * kTwoPi) * axis;
}

std::vector<Eigen::Vector3d> exp_map_series(std::span<const Eigen::Quaterniond> q) {
  std::vector<Eigen::Vector3d> v(q.size());
  for (std::size_t t = 0; t < q.size(); ++t) {
    v[t] = log_map(q[t]);
    if (t > 0) v[t] = unwrap_exp_map(v[t], v[t - 1]);
  }
  return v;
}

}  // namespace locoid
