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

// A worker's buffers for add_window_correlations, kept from one block to the next.
struct CorrelationScratch {
  Eigen::MatrixXd zt;       // the piece's samples, time-major: samples x q
  Eigen::MatrixXd stacked;  // a block of windows' lags side by side: windows x 2 s q
};

// h_rows[o q + c]: the row of H that holds signal (offset o, channel c), for c < m the input u_c
// and for c >= m the output y_(c - m).
std::vector<Eigen::Index> h_rows(const RowLayout& at) {
  const Eigen::Index q = at.m + at.p;
  std::vector<Eigen::Index> rows(static_cast<std::size_t>(2 * at.s * q));
  for (Eigen::Index o = 0; o < 2 * at.s; ++o)
    for (Eigen::Index c = 0; c < q; ++c)
      rows[static_cast<std::size_t>(o * q + c)] =
          c < at.m ? at.input_row(o) + c : at.output_row(o) + (c - at.m);
  return rows;
}

// Windows per product of the lag-stacked copy below: its windows x r block (550 KB on the SLICOT
// case, r = 1080) stays in the L2 cache between the copy and the GEMM.
constexpr Eigen::Index kLagBlockWindows = 64;

// C_d += sum_k z(k) z(k + d)^T over the first `windows` windows of a piece of one experiment
// (windows + 2s - 1 samples), added into lags(:, d q ..). For a block of windows k0 .. k0 + b,
//   [C_0 | C_1 | ... | C_{2s-1}] += Z_{k0}^T [Z_{k0} | Z_{k0+1} | ... | Z_{k0+2s-1}],
// Z_k = zt(k .. k + b, :) (time-major signals, so each Z_k is a plain submatrix): one q x r
// product with a b-long inner dimension instead of 2s q x q ones, which the BLAS runs at a far
// higher rate (q = 27 is too narrow for its kernels); the price is copying Z's lags side by side.
void add_window_correlations(const Experiment& piece,
                             Eigen::Index s,
                             Eigen::Index windows,
                             CorrelationScratch& scratch,
                             Eigen::MatrixXd& lags) {
  const Eigen::Index m = piece.u.rows(), q = m + piece.y.rows();
  Eigen::MatrixXd& zt = scratch.zt;
  zt.resize(piece.samples(), q);
  zt.leftCols(m) = piece.u.transpose();
  zt.rightCols(q - m) = piece.y.transpose();
  scratch.stacked.resize(std::min(kLagBlockWindows, windows), 2 * s * q);
  for (Eigen::Index k0 = 0; k0 < windows; k0 += kLagBlockWindows) {
    const Eigen::Index b = std::min(kLagBlockWindows, windows - k0);
    auto stacked = scratch.stacked.topRows(b);
    // Column by column through std::copy_n, which becomes the C library's memmove: it uses the
    // machine's widest vectors, where Eigen's copy is compiled for baseline SSE2.
    for (Eigen::Index d = 0; d < 2 * s; ++d)
      for (Eigen::Index c = 0; c < q; ++c) std::copy_n(&zt(k0 + d, c), b, &stacked(0, d * q + c));
    detail::add_product(
        detail::Op::kTransposed, zt.middleRows(k0, b), detail::Op::kPlain, stacked, lags);
  }
}

// The columns of hankel_gram's sums: C_d in the first r, then the boundary samples of each record
// j: head(k) (q x J) holds z_j(k) in column j and tail(k) holds z_j(K_j + k), k < 2s - 1.
struct SumsLayout {
  Eigen::Index r, J, offsets;
  Eigen::Index head(Eigen::Index k) const { return r + k * J; }
  Eigen::Index tail(Eigen::Index k) const { return r + (offsets - 1 + k) * J; }
  Eigen::Index columns() const { return r + 2 * (offsets - 1) * J; }
};

// G from the sums. Offsets (o1, o1 + d) hold C_d + sum_{k < o1} E(k, d) with
//   E(k, d) = tail(k) tail(k + d)^T - head(k) head(k + d)^T
//           = [tail(k) head(k)] [tail(k + d) -head(k + d)]^T,
// so going from o1 - 1 to o1 adds, for every lag d at once, one q x 2J by 2J x (2s - o1) q
// product: 2s - 1 BLAS products in all instead of two q x J by J x q ones per pair of offsets.
Eigen::MatrixXd assemble_gram(const RowLayout& at,
                              const SumsLayout& in,
                              const Eigen::MatrixXd& sums) {
  const Eigen::Index q = at.m + at.p, J = in.J, offsets = in.offsets;
  Eigen::MatrixXd plus(2 * J, (offsets - 1) * q);  // column block k: [tail(k) head(k)]^T
  for (Eigen::Index k = 0; k + 1 < offsets; ++k) {
    plus.block(0, k * q, J, q) = sums.middleCols(in.tail(k), J).transpose();
    plus.block(J, k * q, J, q) = sums.middleCols(in.head(k), J).transpose();
  }
  Eigen::MatrixXd minus = plus;  // column block k: [tail(k) -head(k)]^T
  minus.bottomRows(J) *= -1;
  Eigen::MatrixXd running = sums.leftCols(in.r);  // block d: offsets (o1, o1 + d)
  Eigen::MatrixXd G = detail::huge_page_matrix(in.r, in.r);
  const std::vector<Eigen::Index> rows = h_rows(at);
  for (Eigen::Index o1 = 0; o1 < offsets; ++o1) {
    const Eigen::Index lags = offsets - o1;
    if (o1 > 0)
      detail::add_product(detail::Op::kTransposed,
                          plus.middleCols((o1 - 1) * q, q),
                          detail::Op::kPlain,
                          minus.middleCols((o1 - 1) * q, lags * q),
                          running.leftCols(lags * q));
    // Offsets (o1, o1 + d) for every d at once, entry by entry through h_rows: on short records
    // (q = 2, r = 80) block copies of q x q pieces cost a quarter of identify (callgrind). Each
    // pair of offsets is written once (both triangles for d > 0), so G needs no zeroing first
    // (9 MB on the SLICOT case). Both loops write down G's columns.
    const Eigen::Index* row = rows.data() + o1 * q;
    for (Eigen::Index j = 0; j < lags * q; ++j) {  // G(o1 rows, (o1 + d) columns)
      double* column = &G(0, row[j]);
      for (Eigen::Index a = 0; a < q; ++a) column[row[a]] = running(a, j);
    }
    for (Eigen::Index a = 0; a < q; ++a) {  // G((o1 + d) rows, o1 columns), d > 0
      double* column = &G(0, row[a]);
      for (Eigen::Index j = q; j < lags * q; ++j) column[row[j]] = running(a, j);
    }
  }
  return G;
}

}  // namespace

std::vector<WindowBlock> window_blocks(const SampleSource& source,
                                       Eigen::Index s,
                                       Eigen::Index windows_per_block,
                                       int rank,
                                       int ranks) {
  Eigen::Index total = 0;
  for (std::size_t j = 0; j < source.experiments(); ++j)
    total += hankel_columns(source.samples(j), s);
  // This rank's windows are [begin, end) of all windows in a row; offset is where record j's
  // windows start in that row.
  const Eigen::Index begin = total * rank / ranks, end = total * (rank + 1) / ranks;
  std::vector<WindowBlock> out;
  Eigen::Index offset = 0;
  for (std::size_t j = 0; j < source.experiments(); ++j) {
    const Eigen::Index K = hankel_columns(source.samples(j), s);
    const Eigen::Index first = std::max<Eigen::Index>(begin - offset, 0);
    const Eigen::Index last = std::min(end - offset, K);
    for (Eigen::Index k = first; k < last; k += windows_per_block)
      out.push_back({j, k, std::min(windows_per_block, last - k)});
    offset += K;
  }
  return out;
}

Eigen::MatrixXd hankel_gram(const SampleSource& source,
                            Eigen::Index s,
                            int threads,
                            Eigen::Index chunk_samples,
                            Communicator& comm) {
  const RowLayout at{s, source.inputs(), source.outputs()};
  const Eigen::Index q = at.m + at.p, r = 2 * s * q, offsets = 2 * s;
  const auto J = static_cast<Eigen::Index>(source.experiments());

  // The window sums C_d of all experiments, a block of windows (its samples plus the 2s - 1 that
  // follow) at a time; each worker sums its own blocks, added in worker order.
  const std::vector<WindowBlock> blocks =
      window_blocks(source, s, chunk_samples, comm.rank(), comm.size());
  const std::size_t workers = detail::worker_count(blocks.size(), threads);
  std::vector<Eigen::MatrixXd> lags(workers, Eigen::MatrixXd::Zero(q, r));
  std::vector<CorrelationScratch> scratch(workers);
  std::vector<Experiment> piece(workers);
  detail::parallel_for(blocks.size(), threads, [&](std::size_t i, std::size_t worker) {
    const WindowBlock& b = blocks[i];
    add_window_correlations(
        read_range(source, b.experiment, b.first, b.windows + offsets - 1, piece[worker]),
        s,
        b.windows,
        scratch[worker],
        lags[worker]);
  });
  for (std::size_t w = 1; w < workers; ++w) lags.front() += lags[w];

  // Offsets (o1, o1 + d) sum the windows shifted by o1: C_d minus the products of the o1 samples
  // that left at each record's head plus those that entered at its tail,
  //   E(k, d) = sum_j z_j(K_j + k) z_j(K_j + k + d)^T - z_j(k) z_j(k + d)^T,   k < o1,
  // products over the boundary samples of all experiments at once (assemble_gram). Only the first
  // and the last 2s - 1 samples of each record are read for them, by the rank whose block starts
  // the record's windows (head) or ends them (tail: the samples that block reads last), beside the
  // C_d in one matrix (SumsLayout): each column is filled by one rank, so one sum over ranks
  // gathers them.
  const SumsLayout layout{r, J, offsets};
  Eigen::MatrixXd sums = Eigen::MatrixXd::Zero(q, layout.columns());
  sums.leftCols(r) = lags.front();
  Experiment boundary;
  for (const WindowBlock& b : blocks) {
    const auto j = static_cast<Eigen::Index>(b.experiment);
    const Eigen::Index K = hankel_columns(source.samples(b.experiment), s);
    if (b.first == 0) {
      source.read(b.experiment, 0, offsets - 1, boundary);
      for (Eigen::Index k = 0; k + 1 < offsets; ++k)
        sums.col(layout.head(k) + j) << boundary.u.col(k), boundary.y.col(k);
    }
    if (b.first + b.windows == K) {
      source.read(b.experiment, K, offsets - 1, boundary);
      for (Eigen::Index k = 0; k + 1 < offsets; ++k)
        sums.col(layout.tail(k) + j) << boundary.u.col(k), boundary.y.col(k);
    }
  }
  reduce_sum(comm, sums);
  if (!comm.root()) return {};
  return assemble_gram(at, layout, sums);
}

Eigen::MatrixXd hankel_gram(std::span<const Experiment> experiments, Eigen::Index s, int threads) {
  SerialCommunicator one;
  return hankel_gram(MemorySource(experiments), s, threads, kDefaultChunkSamples, one);
}

}  // namespace locoid::detail
