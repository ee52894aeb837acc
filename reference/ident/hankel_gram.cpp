#include "reference/ident/detail/hankel_gram.hpp"

#include <algorithm>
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

// C_d += sum_k z(k) z(k + d)^T over the first `windows` windows of a piece of one experiment
// (windows + 2s - 1 samples), added into lags(:, d q ..): one BLAS product per lag (time-major
// signals, so the lagged operand is a plain submatrix).
void add_window_correlations(const Experiment& piece,
                             Eigen::Index s,
                             Eigen::Index windows,
                             Eigen::MatrixXd& zt,
                             Eigen::MatrixXd& lags) {
  const Eigen::Index m = piece.u.rows(), q = m + piece.y.rows();
  zt.resize(piece.samples(), q);
  zt.leftCols(m) = piece.u.transpose();
  zt.rightCols(q - m) = piece.y.transpose();
  for (Eigen::Index d = 0; d < 2 * s; ++d)
    detail::add_product(detail::Op::kTransposed,
                        zt.middleRows(0, windows),
                        detail::Op::kPlain,
                        zt.middleRows(d, windows),
                        lags.middleCols(d * q, q));
}

}  // namespace

std::vector<WindowBlock> window_blocks(const SampleSource& source,
                                       Eigen::Index s,
                                       Eigen::Index windows_per_block) {
  std::vector<WindowBlock> out;
  for (std::size_t j = 0; j < source.experiments(); ++j)
    for (Eigen::Index k = 0, K = hankel_columns(source.samples(j), s); k < K;
         k += windows_per_block)
      out.push_back({j, k, std::min(windows_per_block, K - k)});
  return out;
}

Eigen::MatrixXd hankel_gram(const SampleSource& source,
                            Eigen::Index s,
                            int threads,
                            Eigen::Index chunk_samples) {
  const RowLayout at{s, source.inputs(), source.outputs()};
  const Eigen::Index q = at.m + at.p, r = 2 * s * q, offsets = 2 * s;
  const auto J = static_cast<Eigen::Index>(source.experiments());

  // The window sums C_d of all experiments, a block of windows (its samples plus the 2s - 1 that
  // follow) at a time; each worker sums its own blocks, added in worker order.
  const std::vector<WindowBlock> blocks = window_blocks(source, s, chunk_samples);
  const std::size_t workers = detail::worker_count(blocks.size(), threads);
  std::vector<Eigen::MatrixXd> lags(workers, Eigen::MatrixXd::Zero(q, r)), zt(workers);
  std::vector<Experiment> piece(workers);
  detail::parallel_for(blocks.size(), threads, [&](std::size_t i, std::size_t worker) {
    const WindowBlock& b = blocks[i];
    source.read(b.experiment, b.first, b.windows + offsets - 1, piece[worker]);
    add_window_correlations(piece[worker], s, b.windows, zt[worker], lags[worker]);
  });
  for (std::size_t w = 1; w < workers; ++w) lags.front() += lags[w];

  // Offsets (o1, o1 + d) sum the windows shifted by o1: C_d minus the products of the o1 samples
  // that left at each record's head plus those that entered at its tail,
  //   E(k, d) = sum_j z_j(K_j + k) z_j(K_j + k + d)^T - z_j(k) z_j(k + d)^T,   k < o1,
  // one q x J by J x q product per (k, d) over the boundary samples of all experiments at once.
  // Only the first and the last 2s - 1 samples of each record are read for them.
  std::vector<Eigen::MatrixXd> head(static_cast<std::size_t>(offsets - 1), Eigen::MatrixXd(q, J));
  std::vector<Eigen::MatrixXd> tail(head);
  Experiment first, last;
  for (Eigen::Index j = 0; j < J; ++j) {
    const auto jj = static_cast<std::size_t>(j);
    const Eigen::Index K = hankel_columns(source.samples(jj), s);
    source.read(jj, 0, offsets - 1, first);
    source.read(jj, K, offsets - 1, last);
    for (Eigen::Index k = 0; k + 1 < offsets; ++k) {
      head[static_cast<std::size_t>(k)].col(j) << first.u.col(k), first.y.col(k);
      tail[static_cast<std::size_t>(k)].col(j) << last.u.col(k), last.y.col(k);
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

Eigen::MatrixXd hankel_gram(std::span<const Experiment> experiments, Eigen::Index s, int threads) {
  return hankel_gram(MemorySource(experiments), s, threads, kDefaultChunkSamples);
}

}  // namespace locoid::detail
