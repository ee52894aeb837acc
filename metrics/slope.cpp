#include "metrics/slope.hpp"

namespace locoid::metrics {

double least_squares_slope(const Eigen::Ref<const Eigen::VectorXd>& x,
                           const Eigen::Ref<const Eigen::VectorXd>& y) {
  const Eigen::VectorXd dx = x.array() - x.mean();
  const Eigen::VectorXd dy = y.array() - y.mean();
  return dx.dot(dy) / dx.squaredNorm();
}

}  // namespace locoid::metrics
