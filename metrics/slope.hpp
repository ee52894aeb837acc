/// @file
/// The least-squares slope of one series against another (log-log error curves in the suite and
/// the tests: consistency, error per dB).
#pragma once

#include <Eigen/Core>

namespace locoid::metrics {

/// sum (x - mean x)(y - mean y) / sum (x - mean x)^2; x and y of the same length >= 2, x not
/// constant.
double least_squares_slope(const Eigen::Ref<const Eigen::VectorXd>& x,
                           const Eigen::Ref<const Eigen::VectorXd>& y);

}  // namespace locoid::metrics
