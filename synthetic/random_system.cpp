#include "synthetic/random_system.hpp"

#include <Eigen/Eigenvalues>
#include <Eigen/QR>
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

/// PBH controllability margin of (A, B): min over the poles lambda of sigma_min([A - lambda I, B])
/// relative to sigma_max([A, B]). Observability of (A, C) is this for (A^T, C^T), since
/// [A^T - lambda I, C^T] is the transpose of [A - lambda I; C].
///
/// sigma_min^2 is taken as the smallest eigenvalue of the Hermitian n x n Gram matrix
/// (A - lambda I)(A - lambda I)^H + B B^H: a few times cheaper than an SVD of the pencil, and
/// accurate (to ~eps sigma_max^2 absolute) far below the kPbhTol^2 = 1e-12 it is compared with.
/// Poles with a negative imaginary part are skipped: their pencil is the conjugate of their
/// partner's and has the same singular values.
double pbh_margin(const Eigen::MatrixXd& A,
                  const Eigen::MatrixXd& B,
                  const std::vector<std::complex<double>>& poles) {
  const Eigen::Index n = A.rows();
  const Eigen::MatrixXd BBt = B * B.transpose();
  const Eigen::MatrixXd scale_gram = A * A.transpose() + BBt;
  const double scale_sq =
      Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(scale_gram, Eigen::EigenvaluesOnly)
          .eigenvalues()(n - 1);
  const Eigen::MatrixXcd A_c = A.cast<std::complex<double>>();
  Eigen::MatrixXcd shifted(n, n), gram(n, n);
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXcd> solver(n);
  double worst_sq = std::numeric_limits<double>::infinity();
  for (const auto& lambda : poles) {
    if (lambda.imag() < 0) continue;
    shifted = A_c;
    shifted.diagonal().array() -= lambda;
    gram.noalias() = shifted * shifted.adjoint();
    gram += BBt.cast<std::complex<double>>();
    solver.compute(gram, Eigen::EigenvaluesOnly);
    worst_sq = std::min(worst_sq, solver.eigenvalues()(0));
  }
  return std::sqrt(std::max(0.0, worst_sq) / scale_sq);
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
    const double observable = pbh_margin(model.A.transpose(), model.C.transpose(), layout.poles);
    const double controllable = m == 0 ? std::numeric_limits<double>::infinity()
                                       : pbh_margin(model.A, model.B, layout.poles);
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
