/// @file
/// Test systems for the stability tests: poles at a chosen radius (stable, marginal or unstable),
/// white-noise inputs and output noise at a chosen SNR.
#pragma once

#include <Eigen/Dense>
#include <cmath>
#include <numbers>
#include <random>
#include <vector>

#include "reference/ident/state_space.hpp"

namespace locoid::testing {

/// A real n x n A whose poles have moduli uniform in [r_min, r_max]: 2 x 2 rotation blocks (and a
/// real pole if n is odd), mixed by a well-conditioned similarity; B, C, D i.i.d. N(0, 1).
inline StateSpaceModel system_with_radius(std::mt19937_64& rng,
                                          Eigen::Index n,
                                          Eigen::Index m,
                                          Eigen::Index p,
                                          double r_min,
                                          double r_max) {
  std::normal_distribution<double> normal;
  std::uniform_real_distribution<double> radius(r_min, r_max), angle(0.05, std::numbers::pi - 0.05);
  Eigen::MatrixXd A = Eigen::MatrixXd::Zero(n, n);
  Eigen::Index i = 0;
  for (; i + 1 < n; i += 2) {
    const double r = radius(rng), w = angle(rng);
    A.block(i, i, 2, 2) << r * std::cos(w), -r * std::sin(w), r * std::sin(w), r * std::cos(w);
  }
  if (i < n) A(i, i) = (normal(rng) < 0 ? -1 : 1) * radius(rng);
  Eigen::MatrixXd T = Eigen::MatrixXd::Identity(n, n);
  for (Eigen::Index k = 0; k < T.size(); ++k) T.data()[k] += 0.3 * normal(rng);
  StateSpaceModel s;
  s.A = T * A * T.inverse();
  const auto random = [&](Eigen::Index rows, Eigen::Index cols) {
    Eigen::MatrixXd M(rows, cols);
    for (Eigen::Index k = 0; k < M.size(); ++k) M.data()[k] = normal(rng);
    return M;
  };
  s.B = random(n, m);
  s.C = random(p, n);
  s.D = random(p, m);
  return s;
}

/// `count` records of N samples: white N(0, 1) inputs, x0 ~ N(0, x0_scale^2), and white output
/// noise scaled per channel to the SNR (dB; infinity = noise-free).
inline std::vector<Experiment> records_of(const StateSpaceModel& truth,
                                          std::mt19937_64& rng,
                                          int count,
                                          Eigen::Index N,
                                          double snr_db,
                                          double x0_scale = 1) {
  std::normal_distribution<double> normal;
  std::vector<Experiment> out;
  for (int j = 0; j < count; ++j) {
    Eigen::MatrixXd u(truth.inputs(), N);
    for (Eigen::Index k = 0; k < u.size(); ++k) u.data()[k] = normal(rng);
    Eigen::VectorXd x0(truth.states());
    for (Eigen::Index k = 0; k < x0.size(); ++k) x0(k) = x0_scale * normal(rng);
    Eigen::MatrixXd y = simulate(truth, u, x0);
    if (std::isfinite(snr_db))
      for (Eigen::Index c = 0; c < y.rows(); ++c) {
        const double rms = std::sqrt(y.row(c).squaredNorm() / static_cast<double>(N));
        const double sigma = rms * std::pow(10.0, -snr_db / 20);
        for (Eigen::Index t = 0; t < N; ++t) y(c, t) += sigma * normal(rng);
      }
    out.push_back({u, y});
  }
  return out;
}

}  // namespace locoid::testing
