#include "reference/ident/detail/hankel_gram.hpp"

#include <vector>

#include "reference/ident/detail/huge_pages.hpp"
#include "reference/ident/detail/lapack.hpp"
#include "reference/ident/detail/parallel.hpp"
#include "reference/ident/hankel.hpp"

namespace locoid::detail {
namespace {

// Where signal (offset o, channel c) sits among H's rows [U_f; U_p; Y_p; Y_f]: U_f holds u at
// offsets s..2s-1, U_p u at 0..s-1, Y_p y at 0..s-1, Y_f y at s..2s-1.
struct RowLayout {
  Eigen::Index s, m, p;
  Eigen::Index input_row(Eigen::Index o) const { return o >= s ? (o - s) * m : s * m + o * m; }
  Eigen::Index output_row(Eigen::Index o) const {
    return o < s ? 2 * s * m + o * p : 2 * s * m + s * p + (o - s) * p;
  }
};

// Adds the q x q correlation block of offsets (o1, o2) into G at H's rows.
void scatter(const RowLayout& at,
             Eigen::Index o1,
             Eigen::Index o2,
             const Eigen::MatrixXd& B,
             Eigen::MatrixXd& G) {
  const Eigen::Index m = at.m, p = at.p;
  const Eigen::Index u1 = at.input_row(o1), u2 = at.input_row(o2);
  const Eigen::Index y1 = at.output_row(o1), y2 = at.output_row(o2);
  G.block(u1, u2, m, m) += B.topLeftCorner(m, m);
  G.block(u1, y2, m, p) += B.topRightCorner(m, p);
  G.block(y1, u2, p, m) += B.bottomLeftCorner(p, m);
  G.block(y1, y2, p, p) += B.bottomRightCorner(p, p);
}

// C_d = sum_k z(k) z(k + d)^T over one experiment's first K windows, added into lags(:, d q ..):
// one BLAS product per lag (time-major signals, so the lagged operand is a plain submatrix).
void add_window_correlations(const Experiment& e,
                             Eigen::Index s,
                             Eigen::MatrixXd& zt,
                             Eigen::MatrixXd& lags) {
  const Eigen::Index m = e.u.rows(), q = m + e.y.rows(), K = hankel_columns(e.samples(), s);
  zt.resize(e.samples(), q);
  zt.leftCols(m) = e.u.transpose();
  zt.rightCols(q - m) = e.y.transpose();
  for (Eigen::Index d = 0; d < 2 * s; ++d)
    detail::add_product(detail::Op::kTransposed,
                        zt.middleRows(0, K),
                        detail::Op::kPlain,
                        zt.middleRows(d, K),
                        lags.middleCols(d * q, q));
}

}  // namespace

Eigen::MatrixXd hankel_gram(std::span<const Experiment> experiments, Eigen::Index s, int threads) {
  const RowLayout at{s, experiments.front().u.rows(), experiments.front().y.rows()};
  const Eigen::Index q = at.m + at.p, r = 2 * s * q, offsets = 2 * s;
  const auto J = static_cast<Eigen::Index>(experiments.size());

  // The window sums C_d of all experiments; each worker sums its own, added in worker order.
  const std::size_t workers = detail::worker_count(experiments.size(), threads);
  std::vector<Eigen::MatrixXd> lags(workers, Eigen::MatrixXd::Zero(q, r)), zt(workers);
  detail::parallel_for(experiments.size(), threads, [&](std::size_t j, std::size_t worker) {
    add_window_correlations(experiments[j], s, zt[worker], lags[worker]);
  });
  for (std::size_t w = 1; w < workers; ++w) lags.front() += lags[w];

  // Offsets (o1, o1 + d) sum the windows shifted by o1: C_d minus the products of the o1 samples
  // that left at each record's head plus those that entered at its tail,
  //   E(k, d) = sum_j z_j(K_j + k) z_j(K_j + k + d)^T - z_j(k) z_j(k + d)^T,   k < o1,
  // one q x J by J x q product per (k, d) over the boundary samples of all experiments at once.
  std::vector<Eigen::MatrixXd> head(static_cast<std::size_t>(offsets - 1), Eigen::MatrixXd(q, J));
  std::vector<Eigen::MatrixXd> tail(head);
  for (Eigen::Index j = 0; j < J; ++j) {
    const Experiment& e = experiments[static_cast<std::size_t>(j)];
    const Eigen::Index K = hankel_columns(e.samples(), s);
    for (Eigen::Index k = 0; k + 1 < offsets; ++k) {
      auto& h = head[static_cast<std::size_t>(k)];
      auto& t = tail[static_cast<std::size_t>(k)];
      h.col(j) << e.u.col(k), e.y.col(k);
      t.col(j) << e.u.col(K + k), e.y.col(K + k);
    }
  }
  Eigen::MatrixXd G = detail::huge_page_matrix(r, r), block(q, q);
  G.setZero();
  for (Eigen::Index d = 0; d < offsets; ++d) {
    block = lags.front().middleCols(d * q, q);  // o1 = 0
    for (Eigen::Index o1 = 0; o1 + d < offsets; ++o1) {
      if (o1 > 0) {
        const auto k = static_cast<std::size_t>(o1 - 1), kd = static_cast<std::size_t>(o1 - 1 + d);
        block.noalias() += tail[k] * tail[kd].transpose();
        block.noalias() -= head[k] * head[kd].transpose();
      }
      scatter(at, o1, o1 + d, block, G);
      if (d > 0) scatter(at, o1 + d, o1, block.transpose(), G);
    }
  }
  return G;
}

}  // namespace locoid::detail
