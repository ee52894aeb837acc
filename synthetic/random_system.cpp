#include "synthetic/random_system.hpp"

#include <Eigen/QR>
#include <Eigen/SVD>
#include <cmath>
#include <complex>
#include <limits>
#include <numbers>
#include <stdexcept>
#include <string>
#include <vector>

#include "synthetic/detail/random.hpp"

namespace locoid::synthetic {
namespace detail {

Eigen::MatrixXd random_orthogonal(std::mt19937_64& rng, Eigen::Index n) {
  const Eigen::HouseholderQR<Eigen::MatrixXd> qr(gaussian_matrix(rng, n, n));
  Eigen::MatrixXd Q = qr.householderQ();
  const Eigen::MatrixXd& R = qr.matrixQR();
  for (Eigen::Index j = 0; j < n; ++j)
    if (R(j, j) < 0) Q.col(j) = -Q.col(j);
  return Q;
}

}  // namespace detail
namespace {

constexpr int kMaxAttempts = 100;
constexpr double kPbhTol = 1e-6;       // relative PBH margin, see random_system's contract
constexpr double kAngleMargin = 0.05;  // complex pole angles in [margin, pi - margin]

void check_spec(const SystemSpec& spec) {
  auto fail = [](const std::string& what, const std::string& got, const std::string& hint) {
    throw std::invalid_argument("random_system: " + what + ": expected " + hint + ", got " + got);
  };
  if (spec.n < 1) fail("n", std::to_string(spec.n), "n >= 1");
  if (spec.m < 0) fail("m", std::to_string(spec.m), "m >= 0 (0 = output-only)");
  if (spec.p < 1) fail("p", std::to_string(spec.p), "p >= 1");
  if (!(spec.min_pole_radius > 0) || !std::isfinite(spec.min_pole_radius))
    fail("min_pole_radius", std::to_string(spec.min_pole_radius), "a finite value > 0");
  if (!(spec.max_pole_radius > 0) || !std::isfinite(spec.max_pole_radius))
    fail("max_pole_radius", std::to_string(spec.max_pole_radius), "a finite value > 0");
  if (spec.min_pole_radius > spec.max_pole_radius)
    fail("min_pole_radius",
         std::to_string(spec.min_pole_radius),
         "at most max_pole_radius = " + std::to_string(spec.max_pole_radius));
  if (!(spec.complex_fraction >= 0 && spec.complex_fraction <= 1))
    fail("complex_fraction", std::to_string(spec.complex_fraction), "a value in [0, 1]");
  if (!(spec.state_basis_condition >= 1) || !std::isfinite(spec.state_basis_condition))
    fail(
        "state_basis_condition", std::to_string(spec.state_basis_condition), "a finite value >= 1");
}

/// Real block-diagonal J holding the poles, and the poles themselves (one of each pair).
struct PoleLayout {
  Eigen::MatrixXd J;
  std::vector<std::complex<double>> poles;  // every eigenvalue of J, pairs listed twice
};

PoleLayout draw_poles(std::mt19937_64& rng, const SystemSpec& spec) {
  const Eigen::Index n = spec.n;
  const Eigen::Index pairs = std::min<Eigen::Index>(
      n / 2,
      static_cast<Eigen::Index>(std::llround(spec.complex_fraction * static_cast<double>(n) / 2)));
  PoleLayout out{Eigen::MatrixXd::Zero(n, n), {}};
  bool first = true;
  auto modulus = [&] {
    const double r = first ? spec.max_pole_radius
                           : detail::uniform(rng, spec.min_pole_radius, spec.max_pole_radius);
    first = false;
    return r;
  };
  Eigen::Index k = 0;
  for (Eigen::Index i = 0; i < pairs; ++i, k += 2) {
    const double r = modulus();
    const double theta = detail::uniform(rng, kAngleMargin, std::numbers::pi - kAngleMargin);
    const double a = r * std::cos(theta), b = r * std::sin(theta);
    // clang-format off
    out.J.block<2, 2>(k, k) << a,  b,
                              -b,  a;
    // clang-format on
    out.poles.emplace_back(a, b);
    out.poles.emplace_back(a, -b);
  }
  for (; k < n; ++k) {
    const double r = modulus();
    const double pole = detail::uniform01(rng) < 0.5 ? -r : r;
    out.J(k, k) = pole;
    out.poles.emplace_back(pole, 0.0);
  }
  return out;
}

/// The similarity T = U diag(s) V^T and its exact inverse V diag(1/s) U^T.
std::pair<Eigen::MatrixXd, Eigen::MatrixXd> draw_basis(std::mt19937_64& rng,
                                                       Eigen::Index n,
                                                       double condition) {
  const Eigen::MatrixXd U = detail::random_orthogonal(rng, n);
  const Eigen::MatrixXd V = detail::random_orthogonal(rng, n);
  Eigen::VectorXd s(n);
  for (Eigen::Index i = 0; i < n; ++i)
    s(i) = n == 1 ? 1.0 : std::pow(condition, static_cast<double>(i) / static_cast<double>(n - 1));
  return {U * s.asDiagonal() * V.transpose(), V * s.cwiseInverse().asDiagonal() * U.transpose()};
}

/// min over the poles of sigma_min of the PBH pencil, relative to the norm of [A, M] (or [A; M]).
double pbh_margin(const Eigen::MatrixXd& A,
                  const Eigen::MatrixXd& M,
                  const std::vector<std::complex<double>>& poles,
                  bool controllability) {
  const Eigen::Index n = A.rows();
  const Eigen::Index rows = controllability ? n : n + M.rows();
  const Eigen::Index cols = controllability ? n + M.cols() : n;
  // The comma initializer stacks side by side when the first block fills the rows, else below.
  const Eigen::MatrixXd stacked = (Eigen::MatrixXd(rows, cols) << A, M).finished();
  const double scale = Eigen::JacobiSVD<Eigen::MatrixXd>(stacked).singularValues()(0);
  Eigen::MatrixXcd pencil = stacked.cast<std::complex<double>>();
  double worst = std::numeric_limits<double>::infinity();
  for (const auto& lambda : poles) {
    pencil.topLeftCorner(n, n) = A.cast<std::complex<double>>();
    pencil.topLeftCorner(n, n).diagonal().array() -= lambda;
    const Eigen::VectorXd sv = Eigen::JacobiSVD<Eigen::MatrixXcd>(pencil).singularValues();
    worst = std::min(worst, sv(n - 1) / scale);
  }
  return worst;
}

}  // namespace

StateSpaceModel random_system(std::mt19937_64& rng, const SystemSpec& spec) {
  check_spec(spec);
  const Eigen::Index n = spec.n, m = spec.m, p = spec.p;
  double worst_margin = 0;
  for (int attempt = 0; attempt < kMaxAttempts; ++attempt) {
    const PoleLayout layout = draw_poles(rng, spec);
    const auto [T, T_inv] = draw_basis(rng, n, spec.state_basis_condition);
    StateSpaceModel model;
    model.A = T * layout.J * T_inv;
    model.B = detail::gaussian_matrix(rng, n, m);
    model.C = detail::gaussian_matrix(rng, p, n);
    model.D = spec.feedthrough ? detail::gaussian_matrix(rng, p, m) : Eigen::MatrixXd::Zero(p, m);
    const double observable = pbh_margin(model.A, model.C, layout.poles, false);
    const double controllable = m == 0 ? std::numeric_limits<double>::infinity()
                                       : pbh_margin(model.A, model.B, layout.poles, true);
    const double margin = std::min(observable, controllable);
    if (margin > kPbhTol) return model;
    worst_margin = std::max(worst_margin, margin);
  }
  throw std::invalid_argument(
      "random_system: no controllable and observable draw in " + std::to_string(kMaxAttempts) +
      " attempts: expected a PBH margin > " + std::to_string(kPbhTol) + ", got at best " +
      std::to_string(worst_margin) +
      " (hint: with m = 1 (or p = 1) every pole must be distinct; widen [min_pole_radius, "
      "max_pole_radius] or add complex pairs)");
}

}  // namespace locoid::synthetic
