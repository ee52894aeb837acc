/// @file
/// Distribution transforms written out here rather than taken from std::*_distribution, whose
/// algorithms the standard leaves to the library: these give the same numbers from the same
/// std::mt19937_64 state on every platform. Internal to locoid::synthetic.
#pragma once

#include <Eigen/Core>
#include <cmath>
#include <cstdint>
#include <limits>
#include <numbers>
#include <random>

namespace locoid::synthetic::detail {

/// Uniform on [0, 1) with 53 random bits.
inline double uniform01(std::mt19937_64& rng) {
  return static_cast<double>(rng() >> 11) * 0x1.0p-53;
}

/// Uniform on [a, b).
inline double uniform(std::mt19937_64& rng, double a, double b) {
  return a + (b - a) * uniform01(rng);
}

/// Uniform integer in [lo, hi] (lo <= hi), by rejection so that no value is favoured.
inline Eigen::Index uniform_index(std::mt19937_64& rng, Eigen::Index lo, Eigen::Index hi) {
  const auto span = static_cast<std::uint64_t>(hi - lo) + 1;  // 0 only if the range is 2^64
  if (span == 0) return static_cast<Eigen::Index>(rng());
  const std::uint64_t limit =
      std::numeric_limits<std::uint64_t>::max() - std::numeric_limits<std::uint64_t>::max() % span;
  std::uint64_t draw = rng();
  while (draw >= limit) draw = rng();
  return lo + static_cast<Eigen::Index>(draw % span);
}

/// Standard normal by Box-Muller (one of the pair; simple and stateless).
inline double gaussian(std::mt19937_64& rng) {
  const double u1 = 1.0 - uniform01(rng);  // (0, 1], so the log is finite
  const double u2 = uniform01(rng);
  return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * std::numbers::pi * u2);
}

/// rows x cols matrix of i.i.d. N(0, 1), filled column by column.
inline Eigen::MatrixXd gaussian_matrix(std::mt19937_64& rng, Eigen::Index rows, Eigen::Index cols) {
  Eigen::MatrixXd M(rows, cols);
  for (Eigen::Index j = 0; j < cols; ++j)
    for (Eigen::Index i = 0; i < rows; ++i) M(i, j) = gaussian(rng);
  return M;
}

/// Haar-distributed n x n orthogonal matrix: QR of a Gaussian matrix with R's diagonal made
/// positive (Mezzadri 2007, "How to generate random matrices from the classical compact groups").
Eigen::MatrixXd random_orthogonal(std::mt19937_64& rng, Eigen::Index n);

}  // namespace locoid::synthetic::detail
