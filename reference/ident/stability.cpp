#include "reference/ident/stability.hpp"

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <Eigen/QR>
#include <Eigen/SVD>
#include <cmath>
#include <limits>
#include <optional>
#include <stdexcept>
#include <vector>

#include "reference/ident/detail/least_distance.hpp"
#include "reference/ident/detail/least_squares.hpp"
#include "reference/ident/detail/message_text.hpp"
#include "reference/ident/detail/sdp_solver.hpp"
#include "reference/ident/state_space.hpp"

namespace locoid {
namespace {

constexpr const char* kCsdp = "CSDP 6.2 (Debian libsdp-dev)";
constexpr const char* kLeastDistance = "Lawson-Hanson least distance (exact QP)";
// The delta of the LMI: rho_bar^2 P - A P A^T >= delta I with P >= I. Small against the margin,
// large against CSDP's 1e-8 feasibility tolerance.
constexpr double kDelta = 1e-7;
// Constraint generation gives up after this many cuts (each cut is one QP).
constexpr int kMaxCuts = 200;
// Bisection steps toward A_ls (the interval halves each time: 2^-60 ~ 1e-18).
constexpr int kBisectionSteps = 60;

double residual(const Eigen::MatrixXd& Gamma, Eigen::Index p, const Eigen::MatrixXd& A) {
  const Eigen::Index rows = Gamma.rows() - p;
  return (Gamma.topRows(rows) * A - Gamma.bottomRows(rows)).norm();
}

}  // namespace

double relative_increase(double before, double after) {
  if (before > 0) return (after - before) / before;
  return after > 0 ? std::numeric_limits<double>::infinity() : 0.0;
}

namespace {

// Gamma = Qg Rg (thin QR, Rg n x n upper triangular). Working on Qg makes the programs depend
// only on range(Gamma): another basis of the same range differs by an orthogonal factor, which
// the Frobenius norm, the trace normalization and the identity blocks do not see.
struct OrthonormalBasis {
  Eigen::MatrixXd Q, R;
};

OrthonormalBasis orthonormal_basis(const Eigen::MatrixXd& Gamma) {
  const Eigen::Index n = Gamma.cols();
  Eigen::HouseholderQR<Eigen::MatrixXd> qr(Gamma);
  OrthonormalBasis b;
  b.Q = qr.householderQ() * Eigen::MatrixXd::Identity(Gamma.rows(), n);
  b.R = qr.matrixQR().topRows(n).triangularView<Eigen::Upper>();
  return b;
}

// A in Gamma's basis from A_q in Qg's basis: Gamma A = Qg Rg A = Qg A_q Rg, so A = Rg^-1 A_q Rg.
Eigen::MatrixXd from_orthonormal(const OrthonormalBasis& b, const Eigen::MatrixXd& A_q) {
  return b.R.triangularView<Eigen::Upper>().solve(A_q * b.R);
}

// ---- lmi: Lacy and Bernstein (2003), docs/stability.md "lmi" -------------------------------
struct LmiOutcome {
  Eigen::MatrixXd A_q;
  detail::SdpSolution sdp;
};

LmiOutcome lmi_stable(const Eigen::MatrixXd& Gq, Eigen::Index p, double rho_bar) {
  const int n = static_cast<int>(Gq.cols());
  const Eigen::Index rows = Gq.rows() - p;
  // [Gamma_up Gamma_down] = Q R: ||Gamma_up X - Gamma_down P||_F = ||R [X; -P]||_F.
  Eigen::MatrixXd up_down(rows, 2 * n);
  up_down << Gq.topRows(rows), Gq.bottomRows(rows);
  Eigen::HouseholderQR<Eigen::MatrixXd> qr(up_down);
  const int r = static_cast<int>(std::min<Eigen::Index>(rows, 2 * n));
  const Eigen::MatrixXd R = qr.matrixQR().topRows(r).triangularView<Eigen::Upper>();

  // Variables: P (upper triangle), X (all), W (upper triangle).
  std::vector<std::vector<int>> ip(n, std::vector<int>(n)), ix = ip, iw = ip;
  int k = 0;
  for (int b = 0; b < n; ++b)
    for (int a = 0; a <= b; ++a) ip[a][b] = ip[b][a] = k++;
  for (int b = 0; b < n; ++b)
    for (int a = 0; a < n; ++a) ix[a][b] = k++;
  for (int b = 0; b < n; ++b)
    for (int a = 0; a <= b; ++a) iw[a][b] = iw[b][a] = k++;

  detail::SdpProblem sdp;
  sdp.blocks = {{2 * n}, {n + r}, {n}};
  sdp.coeffs.resize(static_cast<std::size_t>(k));
  sdp.cost = Eigen::VectorXd::Zero(k);
  const double rho2 = rho_bar * rho_bar;
  for (int b = 0; b < n; ++b) {
    for (int a = 0; a <= b; ++a) {
      const int v = ip[a][b];
      // Block 0: [[rho^2 P - delta I, X], [X^T, P]].
      sdp.add(v, 0, a, b, rho2);
      sdp.add(v, 0, n + a, n + b, 1);
      // Block 1: F = R [X; -P]; P's symmetric unit E_ab puts -R(:, n+a) into F's column b and
      // -R(:, n+b) into column a. F^T sits at rows 0..n-1, columns n..n+r-1.
      for (int i = 0; i < r; ++i) {
        sdp.add(v, 1, b, n + i, -R(i, n + a));
        if (a != b) sdp.add(v, 1, a, n + i, -R(i, n + b));
      }
      // Block 2: P - I >= 0.
      sdp.add(v, 2, a, b, 1);
      // W's entries: block 1's top-left corner; the cost is trace(W).
      sdp.add(iw[a][b], 1, a, b, 1);
    }
    for (int a = 0; a < n; ++a) {
      const int v = ix[a][b];
      sdp.add(v, 0, a, n + b, 1);
      for (int i = 0; i < r; ++i) sdp.add(v, 1, b, n + i, R(i, a));
    }
    sdp.cost(iw[b][b]) = 1;
  }
  for (int a = 0; a < n; ++a) {
    sdp.add_constant(0, a, a, kDelta);
    sdp.add_constant(2, a, a, 1);
  }
  for (int i = 0; i < r; ++i) sdp.add_constant(1, n + i, n + i, -1);

  LmiOutcome out;
  out.sdp = detail::solve_sdp(sdp);
  Eigen::MatrixXd P(n, n), X(n, n);
  for (int b = 0; b < n; ++b)
    for (int a = 0; a < n; ++a) {
      P(a, b) = out.sdp.y(ip[a][b]);
      X(a, b) = out.sdp.y(ix[a][b]);
    }
  // A = X P^-1 = (P^-1 X^T)^T, P symmetric positive definite (P >= I).
  out.A_q = P.llt().solve(X.transpose()).transpose();
  return out;
}

// ---- cg: Siddiqi, Boots and Gordon (2007), docs/stability.md "cg" --------------------------
// argmin ||R1 (A - A_ls)||_F^2 s.t. <G_k, A> <= rho_bar for every cut, exactly: with
// E = R1 (A - A_ls) the objective is ||E||_F^2 and a cut reads <R1^-T G_k, E> <= rho_bar -
// <G_k, A_ls>, so the QP is the least-distance problem of vec(E) (detail::least_distance), and
// A = A_ls + R1^-1 E. Empty when R1 is singular (Gamma_up rank deficient: the objective does
// not hold every direction of A) or the active-set solve failed.
std::optional<Eigen::MatrixXd> cut_qp(const Eigen::MatrixXd& R1,
                                      const Eigen::MatrixXd& A_ls,
                                      const std::vector<Eigen::MatrixXd>& cuts,
                                      double rho_bar,
                                      int& iterations) {
  const Eigen::Index n = R1.cols();
  const Eigen::VectorXd diagonal = R1.diagonal().cwiseAbs();
  if (!(diagonal.minCoeff() >
        static_cast<double>(n) * std::numeric_limits<double>::epsilon() * diagonal.maxCoeff()))
    return std::nullopt;
  const auto c = static_cast<Eigen::Index>(cuts.size());
  Eigen::MatrixXd G(c, n * n);
  Eigen::VectorXd h(c);
  for (Eigen::Index k = 0; k < c; ++k) {
    const Eigen::MatrixXd& cut = cuts[static_cast<std::size_t>(k)];
    const Eigen::MatrixXd W = R1.triangularView<Eigen::Upper>().transpose().solve(cut);
    G.row(k) = -W.reshaped().transpose();
    h(k) = -(rho_bar - (cut.array() * A_ls.array()).sum());
  }
  const std::optional<detail::LeastDistance> qp = detail::least_distance(G, h);
  if (!qp) return std::nullopt;
  iterations += qp->iterations;
  const Eigen::MatrixXd E = qp->x.reshaped(n, n);
  return Eigen::MatrixXd(A_ls + R1.triangularView<Eigen::Upper>().solve(E));
}

// Pulls a stable A back toward A_ls: the largest t in [0, 1] (by bisection) with
// rho(A + t (A_ls - A)) <= rho_bar.
Eigen::MatrixXd bisect_toward(const Eigen::MatrixXd& A_stable,
                              const Eigen::MatrixXd& A_ls,
                              double rho_bar) {
  double lo = 0, hi = 1;
  for (int i = 0; i < kBisectionSteps; ++i) {
    const double mid = 0.5 * (lo + hi);
    if (spectral_radius(A_stable + mid * (A_ls - A_stable)) <= rho_bar)
      lo = mid;
    else
      hi = mid;
  }
  return A_stable + lo * (A_ls - A_stable);
}

struct CgOutcome {
  Eigen::MatrixXd A_q;
  int cuts = 0, iterations = 0;
  bool converged = false;
};

CgOutcome cg_stable(const Eigen::MatrixXd& Gq, Eigen::Index p, double rho_bar) {
  const Eigen::Index n = Gq.cols(), rows = Gq.rows() - p;
  Eigen::HouseholderQR<Eigen::MatrixXd> qr(Gq.topRows(rows));
  // Gamma_up = Q1 R1 (Q1 orthonormal since Gq is): ||Gamma_up A - Gamma_down||_F^2 =
  // ||R1 (A - A_ls)||_F^2 + const.
  const Eigen::MatrixXd R1 = qr.matrixQR().topRows(n).triangularView<Eigen::Upper>();
  const Eigen::MatrixXd A_ls =
      detail::solve_least_squares(Gq.topRows(rows), Gq.bottomRows(rows)).solution;
  std::vector<Eigen::MatrixXd> cuts;
  CgOutcome out;
  Eigen::MatrixXd A = A_ls;
  while (spectral_radius(A) > rho_bar) {
    if (static_cast<int>(cuts.size()) >= kMaxCuts) return out;
    Eigen::JacobiSVD<Eigen::MatrixXd> svd(A, Eigen::ComputeFullU | Eigen::ComputeFullV);
    // The top singular pair: u^T A v = sigma_max > rho_bar >= rho(A)... a cut that every A with
    // sigma_max(A) <= rho_bar satisfies and the current A violates.
    cuts.push_back(svd.matrixU().col(0) * svd.matrixV().col(0).transpose());
    out.cuts = static_cast<int>(cuts.size());
    const std::optional<Eigen::MatrixXd> next = cut_qp(R1, A_ls, cuts, rho_bar, out.iterations);
    if (!next || !next->allFinite()) return out;
    A = *next;
  }
  out.A_q = bisect_toward(A, A_ls, rho_bar);
  out.converged = true;
  return out;
}

void check_inputs(const Eigen::Ref<const Eigen::MatrixXd>& Gamma,
                  Eigen::Index p,
                  const Eigen::Ref<const Eigen::MatrixXd>& A_ls,
                  double margin) {
  const Eigen::Index n = Gamma.cols();
  if (!(margin >= 0 && margin < 1))
    throw std::invalid_argument("enforce_stability: expected a margin in [0, 1), got " +
                                detail::number_text(margin) + " (hint: rho(A) <= 1 - margin)");
  if (p < 1 || Gamma.rows() < n + p || Gamma.rows() % p != 0)
    throw std::invalid_argument(
        "enforce_stability: expected Gamma with s p rows, s p >= n + p, got " +
        std::to_string(Gamma.rows()) + " rows for p = " + std::to_string(p) +
        " and n = " + std::to_string(n) + " (hint: Gamma_s = U_n S_n^(1/2) from the L32 SVD)");
  if (A_ls.rows() != n || A_ls.cols() != n)
    throw std::invalid_argument("enforce_stability: expected A of " + std::to_string(n) + " x " +
                                std::to_string(n) + ", got " + std::to_string(A_ls.rows()) + " x " +
                                std::to_string(A_ls.cols()));
}

}  // namespace

StableA enforce_stability(const Eigen::Ref<const Eigen::MatrixXd>& Gamma_in,
                          Eigen::Index p,
                          const Eigen::Ref<const Eigen::MatrixXd>& A_ls_in,
                          StabilityMethod method,
                          double margin) {
  check_inputs(Gamma_in, p, A_ls_in, margin);
  if (method == StabilityMethod::kAuto)
    throw std::invalid_argument(
        "enforce_stability: got method auto (hint: resolve it to lmi or none first)");
  const Eigen::MatrixXd Gamma = Gamma_in, A_ls = A_ls_in;
  const double rho_bar = 1 - margin;
  StableA out;
  StabilityReport& rep = out.report;
  rep.method = method;
  rep.margin = margin;
  rep.rho_before = spectral_radius(A_ls);
  rep.residual_before = residual(Gamma, p, A_ls);
  out.A = A_ls;
  const auto finish = [&]() {
    rep.rho_after = spectral_radius(out.A);
    rep.residual_after = residual(Gamma, p, out.A);
    rep.changed = !(out.A.array() == A_ls.array()).all();
    rep.residual_increase = relative_increase(rep.residual_before, rep.residual_after);
    if (method != StabilityMethod::kNone && !(rep.rho_after < 1)) {
      rep.success = false;
      rep.message += (rep.message.empty() ? "" : "; ") + std::string("rho(A) = ") +
                     detail::rho_text(rep.rho_after) + " >= 1 after enforcement";
    }
    return out;
  };
  if (method == StabilityMethod::kNone) {
    rep.message = rep.rho_before < 1 ? "no stability enforcement asked; A is stable"
                                     : "no stability enforcement asked; A is unstable";
    return finish();
  }
  if (rep.rho_before <= rho_bar) {
    rep.already_stable = true;
    rep.message =
        "already stable (rho = " + detail::rho_text(rep.rho_before) + " <= 1 - margin), unchanged";
    return finish();
  }
  if (method == StabilityMethod::kPad) {
    // Maciejowski (1995): Gamma A = [Gamma(p+1:sp, :); 0] in least squares.
    Eigen::MatrixXd padded = Eigen::MatrixXd::Zero(Gamma.rows(), Gamma.cols());
    padded.topRows(Gamma.rows() - p) = Gamma.bottomRows(Gamma.rows() - p);
    out.A = detail::solve_least_squares(Gamma, padded).solution;
    rep.solver = "closed form";
    rep.message = "zero block-row padding";
    finish();
    if (rep.success && rep.rho_after > rho_bar)
      rep.message += " (rho = " + detail::rho_text(rep.rho_after) +
                     " > 1 - margin: padding does not honour the margin)";
    return out;
  }

  const OrthonormalBasis basis = orthonormal_basis(Gamma);
  Eigen::MatrixXd A_q;
  if (method == StabilityMethod::kLmi) {
    rep.solver = kCsdp;
    const LmiOutcome lmi = lmi_stable(basis.Q, p, rho_bar);
    rep.solver_code = lmi.sdp.code;
    rep.solver_status = detail::csdp_status(lmi.sdp.code);
    rep.iterations = lmi.sdp.iterations;
    if (!lmi.sdp.usable() || !lmi.A_q.allFinite()) {
      rep.success = false;
      rep.message = "CSDP failed (" + rep.solver_status + "); A left unchanged";
      return finish();
    }
    A_q = lmi.A_q;
    rep.message = "Lacy-Bernstein LMI";
  } else {
    const CgOutcome cg = cg_stable(basis.Q, p, rho_bar);
    rep.solver = kLeastDistance;
    rep.solver_status = cg.converged ? "solved" : "not solved";
    rep.iterations = cg.iterations;
    rep.cuts = cg.cuts;
    if (!cg.converged) {
      rep.success = false;
      rep.message = "constraint generation did not reach rho <= 1 - margin after " +
                    std::to_string(cg.cuts) + " cuts; A left unchanged";
      return finish();
    }
    A_q = cg.A_q;
    rep.message = "constraint generation with " + std::to_string(cg.cuts) +
                  " cuts, then bisection toward the least-squares A";
  }
  // CSDP meets the LMI's constraints to ~1e-8: a radius just above 1 - margin is scaled back
  // (cg's bisection keeps rho <= 1 - margin exactly).
  const double rho_q = spectral_radius(A_q);
  if (rho_q > rho_bar) {
    A_q *= rho_bar / rho_q;
    rep.message += "; scaled by " + std::to_string(rho_bar / rho_q) + " onto rho = 1 - margin";
  }
  out.A = from_orthonormal(basis, A_q);
  return finish();
}

}  // namespace locoid
