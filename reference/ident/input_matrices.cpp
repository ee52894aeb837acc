#include "reference/ident/input_matrices.hpp"

#include <Eigen/Cholesky>
#include <Eigen/QR>
#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>

#include "reference/ident/detail/lapack.hpp"
#include "reference/ident/detail/least_squares.hpp"
#include "reference/ident/detail/output_gram.hpp"
#include "reference/ident/detail/output_regressor.hpp"
#include "reference/ident/detail/parallel.hpp"
#include "reference/ident/initial_state.hpp"

namespace locoid {
namespace {

// The normal equations square the regressor's condition number. Below 1e6 (after Jacobi
// scaling) the solution keeps about 10 significant digits, far below any noise-induced error and
// within the 1e-10 exactness bound; above it the QR fold is used.
constexpr double kNormalEquationsMaxCondition = 1e6;

struct JointProblem {
  StateSpaceModel known_ac;  ///< A, C with zero B, D: the regression's fixed part
  detail::RegressorUnknowns unknowns;
  Eigen::Index n, m, p;
  Eigen::Index q;   ///< regression columns [x0 | vec B | vec D | y]
  Eigen::Index nb;  ///< entries of vec B (and vec D)
};

JointProblem joint_problem(const Eigen::Ref<const Eigen::MatrixXd>& A,
                           const Eigen::Ref<const Eigen::MatrixXd>& C,
                           Eigen::Index m,
                           bool feedthrough) {
  const Eigen::Index n = A.rows(), p = C.rows();
  const auto unknowns =
      feedthrough ? detail::RegressorUnknowns::kX0BD : detail::RegressorUnknowns::kX0BNoFeedthrough;
  const Eigen::Index q = detail::regressor_columns(n, m, p, unknowns);
  return {{A, Eigen::MatrixXd::Zero(n, m), C, Eigen::MatrixXd::Zero(p, m)},
          unknowns,
          n,
          m,
          p,
          q,
          q - n - 1};
}

void unpack_theta(const JointProblem& jp, const Eigen::VectorXd& theta, InputMatrices& out) {
  out.B = Eigen::Map<const Eigen::MatrixXd>(theta.data(), jp.n, jp.m);
  out.D = jp.unknowns == detail::RegressorUnknowns::kX0BD
              ? Eigen::MatrixXd(
                    Eigen::Map<const Eigen::MatrixXd>(theta.data() + jp.n * jp.m, jp.p, jp.m))
              : Eigen::MatrixXd::Zero(jp.p, jp.m);
}

// The joint least squares through the normal equations of the structured Gram matrices
// (output_gram.hpp), each x0_j eliminated by its Schur complement:
//   N = sum_j G_bb - G_bo G_oo^{-1} G_ob,  N theta = sum_j g_b - G_bo G_oo^{-1} g_o,
//   x0_j = G_oo^{-1} (g_o - G_ob theta).
// The sums over j are additive over ranks (each adds its own experiments). Empty on every rank
// when the conditioning makes the squared problem unsafe.
std::optional<InputMatrices> joint_by_normal_equations(const JointProblem& jp,
                                                       const SampleSource& source,
                                                       int threads,
                                                       Eigen::Index chunk_samples,
                                                       Communicator& comm) {
  const Eigen::Index n = jp.n, nb = jp.nb, y = jp.q - 1;
  const std::vector<std::size_t> owned = owned_experiments(source, comm.rank(), comm.size());
  std::vector<Eigen::MatrixXd> grams(owned.size());
  const detail::OutputRegressionGram gram(jp.known_ac, jp.unknowns);
  detail::parallel_for(owned.size(), threads, [&](std::size_t i, std::size_t) {
    grams[i] = gram(source, owned[i], chunk_samples);
  });
  // [N | rhs | count of experiments whose G_oo is unsafe (in row 0)], summed on rank 0.
  Eigen::MatrixXd sums = Eigen::MatrixXd::Zero(nb, nb + 2);
  std::vector<double> conditions(source.experiments(), 0.0);
  for (std::size_t i = 0; i < owned.size(); ++i) {
    const Eigen::MatrixXd& G = grams[i];
    const double condition_oo = detail::spd_condition(G.topLeftCorner(n, n));
    if (!(condition_oo <= kNormalEquationsMaxCondition)) {
      sums(0, nb + 1) += 1;
      continue;
    }
    conditions[owned[i]] = std::sqrt(condition_oo);
    const Eigen::LLT<Eigen::MatrixXd> Goo(G.topLeftCorner(n, n));
    sums.leftCols(nb).noalias() +=
        G.block(n, n, nb, nb) - G.block(n, 0, nb, n) * Goo.solve(G.block(0, n, n, nb));
    sums.col(nb).noalias() +=
        G.block(n, y, nb, 1) - G.block(n, 0, nb, n) * Goo.solve(G.block(0, y, n, 1));
  }
  reduce_sum(comm, sums);
  // Rank 0 solves; solved = [1 if safe, condition_bd, theta] goes to every rank.
  Eigen::MatrixXd solved = Eigen::MatrixXd::Zero(nb + 2, 1);
  if (comm.root() && sums(0, nb + 1) == 0) {
    const auto N = sums.leftCols(nb);
    // Jacobi scaling, so that the condition number measures the problem and not the units.
    const Eigen::VectorXd scale = N.diagonal().cwiseMax(0).cwiseSqrt().cwiseInverse();
    if (scale.allFinite()) {
      const Eigen::MatrixXd Ns = scale.asDiagonal() * N * scale.asDiagonal();
      const double condition_bd = detail::spd_condition(Ns);
      if (condition_bd <= kNormalEquationsMaxCondition) {
        solved(0) = 1;
        solved(1) = std::sqrt(condition_bd);
        solved.bottomRows(nb) = scale.asDiagonal() * Eigen::LLT<Eigen::MatrixXd>(Ns).solve(
                                                         scale.asDiagonal() * sums.col(nb));
      }
    }
  }
  comm.broadcast({solved.data(), static_cast<std::size_t>(solved.size())});
  if (solved(0) != 1) return std::nullopt;
  InputMatrices out;
  out.condition_bd = solved(1);
  const Eigen::VectorXd theta = solved.bottomRows(nb);
  unpack_theta(jp, theta, out);
  out.x0.resize(source.experiments());
  for (std::size_t i = 0; i < owned.size(); ++i) {
    const Eigen::MatrixXd& G = grams[i];
    out.x0[owned[i]] = Eigen::LLT<Eigen::MatrixXd>(G.topLeftCorner(n, n))
                           .solve(G.block(0, y, n, 1) - G.block(0, n, n, nb) * theta);
  }
  out.condition_x0 = gather_initial_states(comm, owned, n, out.x0, conditions);
  return out;
}

// The same least squares by QR: per experiment [O_j | Phi_j | y_j] = Q_j [R_oo R_ob r_o;
// 0 R_bb r_b; 0 0 r_e], the [R_bb r_b] rows of all experiments stacked and solved, then
// R_oo x0_j = r_o - R_ob theta. Accurate for any conditioning, ~30x the flops. The stacked rows
// of several ranks are merged by the TSQR tree.
InputMatrices joint_by_qr(const JointProblem& jp,
                          const SampleSource& source,
                          Eigen::Index chunk_samples,
                          Communicator& comm) {
  const Eigen::Index n = jp.n, q = jp.q, nb = jp.nb;
  const std::vector<std::size_t> owned = owned_experiments(source, comm.rank(), comm.size());
  std::vector<Eigen::MatrixXd> top_rows;  // [R_oo R_ob r_o] of each owned experiment
  detail::QrAccumulator shared(nb + 1);   // the stacked [R_bb r_b] rows of all experiments
  for (const std::size_t j : owned) {
    detail::QrAccumulator acc(q);
    detail::fold_output_regression(jp.known_ac, source, j, jp.unknowns, acc, chunk_samples);
    top_rows.push_back(acc.r().topRows(n));
    shared.add_rows(acc.r().bottomRightCorner(q - n, nb + 1));
  }
  Eigen::MatrixXd R = shared.r();
  combine_triangular(comm, R);
  // Rank 0 solves; solved = [condition_bd, theta] goes to every rank.
  Eigen::MatrixXd solved = Eigen::MatrixXd::Zero(nb + 1, 1);
  if (comm.root()) {
    const detail::LeastSquares bd =
        detail::solve_triangular_least_squares(R.topLeftCorner(nb, nb), R.topRightCorner(nb, 1));
    solved(0) = bd.condition;
    solved.bottomRows(nb) = bd.solution.col(0);
  }
  comm.broadcast({solved.data(), static_cast<std::size_t>(solved.size())});
  InputMatrices out;
  out.condition_bd = solved(0);
  const Eigen::VectorXd theta = solved.bottomRows(nb);
  unpack_theta(jp, theta, out);
  out.x0.resize(source.experiments());
  std::vector<double> conditions(source.experiments(), 0.0);
  for (std::size_t i = 0; i < owned.size(); ++i) {
    const Eigen::MatrixXd& top = top_rows[i];
    const Eigen::VectorXd rhs = top.col(q - 1) - top.middleCols(n, nb) * theta;
    const detail::LeastSquares x0 = detail::solve_triangular_least_squares(top.leftCols(n), rhs);
    out.x0[owned[i]] = x0.solution.col(0);
    conditions[owned[i]] = x0.condition;
  }
  out.condition_x0 = gather_initial_states(comm, owned, n, out.x0, conditions);
  return out;
}

}  // namespace

InputMatrices input_matrices_joint(const Eigen::Ref<const Eigen::MatrixXd>& A,
                                   const Eigen::Ref<const Eigen::MatrixXd>& C,
                                   std::span<const Experiment> experiments,
                                   bool feedthrough,
                                   int threads) {
  SerialCommunicator one;
  return input_matrices_joint(
      A, C, MemorySource(experiments), feedthrough, threads, kDefaultChunkSamples, one);
}

InputMatrices input_matrices_joint(const Eigen::Ref<const Eigen::MatrixXd>& A,
                                   const Eigen::Ref<const Eigen::MatrixXd>& C,
                                   const SampleSource& source,
                                   bool feedthrough,
                                   int threads,
                                   Eigen::Index chunk_samples,
                                   Communicator& comm) {
  const JointProblem jp = joint_problem(A, C, source.inputs(), feedthrough);
  if (std::optional<InputMatrices> fast =
          joint_by_normal_equations(jp, source, threads, chunk_samples, comm))
    return *fast;
  return joint_by_qr(jp, source, chunk_samples, comm);
}

InputMatrices input_matrices_eq11(const Eigen::Ref<const Eigen::MatrixXd>& A,
                                  const Eigen::Ref<const Eigen::MatrixXd>& C,
                                  const Eigen::Ref<const Eigen::MatrixXd>& L,
                                  Eigen::Index s,
                                  bool feedthrough) {
  const Eigen::Index n = A.rows(), p = C.rows(), m = L.rows() / (2 * s) - p;
  const Eigen::Index sm = s * m, sp = s * p, yp = 2 * sm, yf = 2 * sm + sp, r = sp - n;
  // CA[k] = C A^k for k = 0..s-1: the model's Gamma_s, whose complement is U2, and H_s's blocks.
  std::vector<Eigen::MatrixXd> CA(static_cast<std::size_t>(s));
  CA[0] = C;
  for (Eigen::Index k = 1; k < s; ++k)
    CA[static_cast<std::size_t>(k)] = CA[static_cast<std::size_t>(k - 1)] * A;
  Eigen::MatrixXd Gamma(sp, n);
  for (Eigen::Index k = 0; k < s; ++k) Gamma.middleRows(k * p, p) = CA[static_cast<std::size_t>(k)];
  // U2 spans the complement of this (A, C)'s Gamma_s, so that U2^T Gamma_s X = 0 holds exactly for
  // the model being completed. The SVD's U_n (Gamma_s before the shift-invariance fit) leaves part
  // of the state term in the equation on noisy data (CD player: 58.8 % fit against 66.8 %).
  const Eigen::MatrixXd U2 =
      Eigen::MatrixXd(Eigen::HouseholderQR<Eigen::MatrixXd>(Gamma).householderQ()).rightCols(r);
  // G = [L31 L32 L41], W = [L21 L22 L11] (row blocks U_f, U_p, Y_p, Y_f of sizes sm, sm, sp,
  // sp): Y_p on every input direction, Y_f on U_f's, where U2^T removes the state term and the
  // noise is uncorrelated with the inputs (Verhaegen 1994, PO-MOESP).
  Eigen::MatrixXd G(sp, 3 * sm), W(sm, 3 * sm);
  G << L.block(yp, 0, sp, 2 * sm), L.block(yf, 0, sp, sm);
  W << L.block(sm, 0, sm, 2 * sm), L.topLeftCorner(sm, sm);
  // W^T = Qw T (thin QR): ||U2^T G - U2^T H W||_F^2 = ||U2^T G Qw - U2^T H T^T||_F^2 + a term
  // without H, so the least squares shrinks from 3sm to sm columns.
  const Eigen::HouseholderQR<Eigen::MatrixXd> qr(W.transpose());
  const Eigen::MatrixXd Qw = qr.householderQ() * Eigen::MatrixXd::Identity(3 * sm, sm);
  const Eigen::MatrixXd rhs = U2.transpose() * G * Qw;  // r x sm
  const Eigen::MatrixXd Tt = qr.matrixQR().topRows(sm).triangularView<Eigen::Upper>().transpose();

  // U2^T H = [N_0 Theta, ..., N_{s-1} Theta] with Theta = [D; B] and
  // N_i = [M_i, sum_{k>i} M_k C A^{k-i-1}], M_k = U2^T(:, kp:(k+1)p) (H is block-lower-triangular
  // Toeplitz in D, CB, CAB, ...). Then vec(U2^T H T^T) = sum_i (T^T_i^T kron N_i) vec(Theta),
  // T^T_i = rows im..(i+1)m of T^T: one linear least squares in vec(Theta).
  const Eigen::Index q = (feedthrough ? p : 0) + n;  // rows of Theta
  Eigen::MatrixXd X = Eigen::MatrixXd::Zero(r * sm, q * m), Ni(r, q);
  for (Eigen::Index i = 0; i < s; ++i) {
    if (feedthrough) Ni.leftCols(p) = U2.middleRows(i * p, p).transpose();
    auto b_cols = Ni.rightCols(n);
    b_cols.setZero();
    for (Eigen::Index k = i + 1; k < s; ++k)
      b_cols.noalias() +=
          U2.middleRows(k * p, p).transpose() * CA[static_cast<std::size_t>(k - i - 1)];
    for (Eigen::Index c = 0; c < sm; ++c)
      for (Eigen::Index j = 0; j < m; ++j)
        if (const double w = Tt(i * m + j, c); w != 0) X.block(c * r, j * q, r, q) += w * Ni;
  }
  const detail::LeastSquares ls =
      detail::solve_least_squares(X, Eigen::Map<const Eigen::VectorXd>(rhs.data(), rhs.size()));
  const Eigen::Map<const Eigen::MatrixXd> theta(ls.solution.data(), q, m);
  InputMatrices out;
  out.condition_bd = ls.condition;
  out.D = feedthrough ? Eigen::MatrixXd(theta.topRows(p)) : Eigen::MatrixXd::Zero(p, m);
  out.B = theta.bottomRows(n);
  return out;
}

}  // namespace locoid
