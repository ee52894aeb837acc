#include "reference/ident/input_matrices.hpp"

#include <algorithm>

#include "reference/ident/least_squares.hpp"
#include "reference/ident/output_regressor.hpp"

namespace locoid {

InputMatrices input_matrices_joint(const Eigen::Ref<const Eigen::MatrixXd>& A,
                                   const Eigen::Ref<const Eigen::MatrixXd>& C,
                                   std::span<const Experiment> experiments,
                                   bool feedthrough) {
  const Eigen::Index n = A.rows(), p = C.rows(), m = experiments.front().u.rows();
  const auto unknowns =
      feedthrough ? detail::RegressorUnknowns::kX0BD : detail::RegressorUnknowns::kX0BNoFeedthrough;
  const Eigen::Index q = detail::regressor_columns(n, m, p, unknowns);
  const Eigen::Index nb = q - n - 1;  // entries of vec B (and vec D)
  const StateSpaceModel known_ac{A, Eigen::MatrixXd::Zero(n, m), C, Eigen::MatrixXd::Zero(p, m)};

  // Per experiment: [O_j | Phi_j | y_j] = Q_j [R_oo R_ob r_o; 0 R_bb r_b; 0 0 r_e].
  std::vector<Eigen::MatrixXd> top_rows;  // [R_oo R_ob r_o] of each experiment
  detail::QrAccumulator shared(nb + 1);   // the stacked [R_bb r_b] rows of all experiments
  for (const Experiment& e : experiments) {
    detail::QrAccumulator acc(q);
    detail::fold_output_regression(known_ac, e, unknowns, acc);
    top_rows.push_back(acc.r().topRows(n));
    shared.add_rows(acc.r().bottomRightCorner(q - n, nb + 1));
  }
  InputMatrices out;
  const detail::LeastSquares bd = detail::solve_triangular_least_squares(
      shared.r().topLeftCorner(nb, nb), shared.r().topRightCorner(nb, 1));
  out.condition_bd = bd.condition;
  const Eigen::VectorXd theta = bd.solution.col(0);
  out.B = Eigen::Map<const Eigen::MatrixXd>(theta.data(), n, m);
  out.D = feedthrough
              ? Eigen::MatrixXd(Eigen::Map<const Eigen::MatrixXd>(theta.data() + n * m, p, m))
              : Eigen::MatrixXd::Zero(p, m);
  for (const Eigen::MatrixXd& top : top_rows) {
    // R_oo x0 = r_o - R_ob theta
    const Eigen::VectorXd rhs = top.col(q - 1) - top.middleCols(n, nb) * theta;
    const detail::LeastSquares x0 = detail::solve_triangular_least_squares(top.leftCols(n), rhs);
    out.x0.push_back(x0.solution.col(0));
    out.condition_x0 = std::max(out.condition_x0, x0.condition);
  }
  return out;
}

InputMatrices input_matrices_eq11(const Eigen::Ref<const Eigen::MatrixXd>& A,
                                  const Eigen::Ref<const Eigen::MatrixXd>& C,
                                  const Eigen::Ref<const Eigen::MatrixXd>& U2,
                                  const Eigen::Ref<const Eigen::MatrixXd>& L11,
                                  const Eigen::Ref<const Eigen::MatrixXd>& L31,
                                  Eigen::Index s,
                                  bool feedthrough) {
  const Eigen::Index n = A.rows(), p = C.rows(), m = L11.rows() / s, r = U2.cols();
  // Xi = U2^T L31 L11^{-1}, via L11^T Xi^T = (U2^T L31)^T (L11 lower triangular).
  const Eigen::MatrixXd U2tL31 = U2.transpose() * L31;
  const Eigen::MatrixXd Xi =
      L11.transpose().triangularView<Eigen::Upper>().solve(U2tL31.transpose()).transpose();
  // CA[k] = C A^k for k = 0..s-2.
  std::vector<Eigen::MatrixXd> CA(static_cast<std::size_t>(std::max<Eigen::Index>(s - 1, 0)));
  if (s > 1) CA[0] = C;
  for (Eigen::Index k = 1; k + 1 < s; ++k)
    CA[static_cast<std::size_t>(k)] = CA[static_cast<std::size_t>(k - 1)] * A;

  const Eigen::Index unknowns = (feedthrough ? p : 0) + n;  // rows of [D; B]
  Eigen::MatrixXd M(s * r, unknowns), rhs(s * r, m);
  for (Eigen::Index i = 0; i < s; ++i) {
    auto rows = M.middleRows(i * r, r);
    if (feedthrough) rows.leftCols(p) = U2.middleRows(i * p, p).transpose();
    auto b_cols = rows.rightCols(n);
    b_cols.setZero();
    for (Eigen::Index k = i + 1; k < s; ++k)
      b_cols.noalias() +=
          U2.middleRows(k * p, p).transpose() * CA[static_cast<std::size_t>(k - i - 1)];
    rhs.middleRows(i * r, r) = Xi.middleCols(i * m, m);
  }
  const detail::LeastSquares ls = detail::solve_least_squares(M, rhs);
  InputMatrices out;
  out.condition_bd = ls.condition;
  out.D = feedthrough ? Eigen::MatrixXd(ls.solution.topRows(p)) : Eigen::MatrixXd::Zero(p, m);
  out.B = ls.solution.bottomRows(n);
  return out;
}

}  // namespace locoid
