#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

#include "synthetic/detail/random.hpp"
#include "synthetic/random_system.hpp"

namespace locoid::synthetic {
namespace {

/// Samples discarded before a low-pass record starts: at least 200, and 20 / cutoff so that the
/// filter's start-up transient (time constant ~ 1 / cutoff samples) has died out.
Eigen::Index low_pass_burn_in(double cutoff) {
  return std::max<Eigen::Index>(200, static_cast<Eigen::Index>(std::ceil(20.0 / cutoff)));
}

/// Zero sample mean, unit sample variance (divisor N) per row; constant rows become zeros.
void standardize_rows(Eigen::MatrixXd& u) {
  const Eigen::Index N = u.cols();
  for (Eigen::Index i = 0; i < u.rows(); ++i) {
    if (N == 0) continue;
    auto row = u.row(i);
    row.array() -= row.mean();
    const double sd = std::sqrt(row.squaredNorm() / static_cast<double>(N));
    if (sd > 1e-12 * (1.0 + row.cwiseAbs().maxCoeff()) && sd > 0)
      row /= sd;
    else
      row.setZero();
  }
}

Eigen::MatrixXd prbs(std::mt19937_64& rng, Eigen::Index m, Eigen::Index N, Eigen::Index hold) {
  Eigen::MatrixXd u(m, N);
  for (Eigen::Index i = 0; i < m; ++i) {
    Eigen::Index left = detail::uniform_index(rng, 1, hold);  // first hold is shortened
    double level = detail::uniform01(rng) < 0.5 ? -1.0 : 1.0;
    for (Eigen::Index t = 0; t < N; ++t) {
      if (left == 0) {
        level = detail::uniform01(rng) < 0.5 ? -1.0 : 1.0;
        left = hold;
      }
      u(i, t) = level;
      --left;
    }
  }
  return u;
}

Eigen::MatrixXd multisine(std::mt19937_64& rng,
                          Eigen::Index m,
                          Eigen::Index N,
                          Eigen::Index max_lines) {
  Eigen::MatrixXd u = Eigen::MatrixXd::Zero(m, N);
  const Eigen::Index bins = N >= 3 ? (N - 1) / 2 : 0;
  const Eigen::Index lines = std::min(bins, max_lines);
  for (Eigen::Index i = 0; i < m; ++i) {
    for (Eigen::Index l = 0; l < lines; ++l) {
      // ceil((l + 1) bins / lines): strictly increasing, from >= 1 up to bins.
      const Eigen::Index k = ((l + 1) * bins + lines - 1) / lines;
      const double phi = detail::uniform(rng, 0.0, 2.0 * std::numbers::pi);
      for (Eigen::Index t = 0; t < N; ++t)
        // Reduce k t mod N first so the phase stays accurate for long records.
        u(i, t) += std::cos(2.0 * std::numbers::pi * static_cast<double>((k * t) % N) /
                                static_cast<double>(N) +
                            phi);
    }
  }
  return u;
}

/// 2nd-order Butterworth low-pass by the bilinear transform with prewarping: H(s) = 1 / (s^2 +
/// sqrt(2) s + 1) at s = (1 / K) (1 - z^-1) / (1 + z^-1), K = tan(wc / 2).
Eigen::MatrixXd low_pass(std::mt19937_64& rng, Eigen::Index m, Eigen::Index N, double cutoff) {
  const double K = std::tan(cutoff / 2.0);
  const double norm = 1.0 / (1.0 + std::numbers::sqrt2 * K + K * K);
  const double b0 = K * K * norm, b1 = 2.0 * b0, b2 = b0;
  const double a1 = 2.0 * (K * K - 1.0) * norm, a2 = (1.0 - std::numbers::sqrt2 * K + K * K) * norm;
  Eigen::MatrixXd u(m, N);
  for (Eigen::Index i = 0; i < m; ++i) {
    double x1 = 0, x2 = 0, y1 = 0, y2 = 0;
    for (Eigen::Index t = -low_pass_burn_in(cutoff); t < N; ++t) {
      const double x = detail::gaussian(rng);
      const double y = b0 * x + b1 * x1 + b2 * x2 - a1 * y1 - a2 * y2;
      x2 = x1;
      x1 = x;
      y2 = y1;
      y1 = y;
      if (t >= 0) u(i, t) = y;
    }
  }
  return u;
}

}  // namespace

Eigen::MatrixXd make_input(std::mt19937_64& rng,
                           InputKind kind,
                           Eigen::Index m,
                           Eigen::Index N,
                           const InputOptions& options) {
  if (m < 0 || N < 0)
    throw std::invalid_argument("make_input: expected m >= 0 and N >= 0, got m = " +
                                std::to_string(m) + ", N = " + std::to_string(N));
  if (options.prbs_hold < 1)
    throw std::invalid_argument("make_input: prbs_hold: expected >= 1, got " +
                                std::to_string(options.prbs_hold) + " (hint: 1 = white binary)");
  if (options.multisine_max_lines < 1)
    throw std::invalid_argument("make_input: multisine_max_lines: expected >= 1, got " +
                                std::to_string(options.multisine_max_lines));
  if (!(options.low_pass_cutoff_rad > 0 && options.low_pass_cutoff_rad < std::numbers::pi))
    throw std::invalid_argument(
        "make_input: low_pass_cutoff_rad: expected a value in (0, pi), got " +
        std::to_string(options.low_pass_cutoff_rad) +
        " (hint: rad/sample; pi is the Nyquist frequency)");
  Eigen::MatrixXd u;
  switch (kind) {
    case InputKind::kWhiteGaussian:
      u = detail::gaussian_matrix(rng, m, N);
      break;
    case InputKind::kPrbs:
      u = prbs(rng, m, N, options.prbs_hold);
      break;
    case InputKind::kMultisine:
      u = multisine(rng, m, N, options.multisine_max_lines);
      break;
    case InputKind::kLowPass:
      u = low_pass(rng, m, N, options.low_pass_cutoff_rad);
      break;
    default:
      throw std::invalid_argument("make_input: unknown InputKind " +
                                  std::to_string(static_cast<int>(kind)));
  }
  standardize_rows(u);
  return u;
}

Eigen::MatrixXd make_input(std::mt19937_64& rng, InputKind kind, Eigen::Index m, Eigen::Index N) {
  return make_input(rng, kind, m, N, InputOptions{});
}

}  // namespace locoid::synthetic
