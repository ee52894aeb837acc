#include "reference/ident/r_factor.hpp"

#include <algorithm>
#include <stdexcept>
#include <string>
#include <vector>

#include "reference/ident/detail/hankel_gram.hpp"
#include "reference/ident/detail/lapack.hpp"
#include "reference/ident/detail/message_text.hpp"
#include "reference/ident/detail/parallel.hpp"
#include "reference/ident/detail/stopwatch.hpp"
#include "reference/ident/hankel.hpp"

namespace locoid {
namespace {

// Windows per streamed chunk: 2048 rows keep dtpqrt in its level-3 regime (the chunk is much
// taller than its nb = 64 panels) while the chunk stays small next to the r x r factor.
constexpr Eigen::Index kChunkRows = 2048;
// Cholesky of the Gram matrix: G = H H^T carries absolute rounding errors of ~eps ||H||^2, so the
// i-th singular value of L keeps a relative accuracy of ~eps (sigma_1 / sigma_i)^2. At
// rcond(G) >= 1e-13 (cond(H) <= 3e6) that is 1e-3 or better for every singular value, and far
// better for the signal ones that carry the model; noisy records down to ~40 dB pass. Below it
// the factor is at rounding level (noise-free data, where H is rank deficient) and stream is used.
constexpr double kGramMinRcond = 1e-13;

// The factor is unique up to the signs of L's columns; make the diagonal non-negative so that
// every strategy returns the same matrix.
void normalize_signs(Eigen::MatrixXd& L) {
  for (Eigen::Index j = 0; j < L.cols(); ++j)
    if (L(j, j) < 0) L.col(j) = -L.col(j);
}

// Windows folded with fold_rows_to_rank (the qr strategy) drop, per chunk of windows, the
// columns left at most this fraction of the chunk's norm: the residual of noise-free Hankel data
// after its first 2sm + n columns, which a full Householder QR reduces to rounding noise of
// ~1e-15 of the chunk (measured on the SLICOT case). The factor then carries a backward error of
// at most 1e-12 ||H||_F, and L L^T an error of at most 1e-24 ||H||_F^2; data with any noise
// (30 dB leaves 3e-2) are folded whole.
constexpr double kRankDrop = 1e-12;

// The upper factor R = L^T of the windows; `drop` > 0 folds them with fold_rows_to_rank.
Eigen::MatrixXd stream_upper(const SampleSource& source,
                             Eigen::Index s,
                             int threads,
                             Eigen::Index chunk_samples,
                             Communicator& comm,
                             double drop) {
  const Eigen::Index r = 2 * s * (source.inputs() + source.outputs());
  const std::vector<detail::WindowBlock> blocks =
      detail::window_blocks(source, s, chunk_samples, comm.rank(), comm.size());
  // Each worker reads its blocks (the windows' samples plus the 2s - 1 that follow) and folds
  // them, kChunkRows windows at a time, into its own factor (R_w^T R_w = sum of B^T B).
  const std::size_t workers = detail::worker_count(blocks.size(), threads);
  std::vector<Eigen::MatrixXd> partial(workers, Eigen::MatrixXd::Zero(r, r)), rows(workers);
  std::vector<Experiment> piece(workers);
  std::vector<Eigen::Index> boundary(workers, 0);  // where a worker's last fold found the rank
  detail::parallel_for(blocks.size(), threads, [&](std::size_t i, std::size_t worker) {
    const detail::WindowBlock& b = blocks[i];
    const Experiment& samples =
        read_range(source, b.experiment, b.first, b.windows + 2 * s - 1, piece[worker]);
    Eigen::MatrixXd& B = rows[worker];
    for (Eigen::Index k = 0; k < b.windows; k += kChunkRows) {
      B.resize(std::min(kChunkRows, b.windows - k), r);
      hankel_rows_transposed(samples, s, k, B);
      if (drop > 0)
        boundary[worker] = detail::fold_rows_to_rank(partial[worker], B, drop, boundary[worker]);
      else
        detail::fold_rows(partial[worker], B);
    }
  });
  // Merge: QR of [R_0; R_w] with R_w upper triangular (dtpqrt with l = r).
  for (std::size_t w = 1; w < partial.size(); ++w) detail::fold_rows(partial[0], partial[w], r);
  // Then the ranks' factors, the same merge along a tree.
  combine_triangular(comm, partial[0]);
  return partial[0];
}

}  // namespace

RFactor r_factor(std::span<const Experiment> experiments,
                 Eigen::Index s,
                 RFactorStrategy strategy,
                 int threads) {
  SerialCommunicator one;
  return r_factor(MemorySource(experiments), s, strategy, threads, kDefaultChunkSamples, one);
}

RFactor r_factor(const SampleSource& source,
                 Eigen::Index s,
                 RFactorStrategy strategy,
                 int threads,
                 Eigen::Index chunk_samples,
                 Communicator& comm) {
  RFactor out;
  detail::Stopwatch clock;
  if (strategy == RFactorStrategy::kGram || strategy == RFactorStrategy::kAuto) {
    Eigen::MatrixXd G = detail::hankel_gram(source, s, threads, chunk_samples, comm);
    out.hankel_seconds = clock.lap();
    // Rank 0 alone holds G: it decides, and every rank follows (both doubles: positive, rcond).
    double verdict[2] = {0, 0};
    if (comm.root()) verdict[0] = detail::cholesky_lower(G, verdict[1]) ? 1 : 0;
    comm.broadcast(verdict);
    const bool positive = verdict[0] == 1;
    const double rcond = verdict[1];
    out.factor_seconds = clock.lap();
    if (positive && rcond >= kGramMinRcond) {
      out.L = std::move(G);  // dpotrf's diagonal is positive: already sign normalized
      out.used = RFactorStrategy::kGram;
      return out;
    }
    out.note = positive ? "gram: reciprocal condition " + detail::number_text(rcond) +
                              " below 1e-13, fell back to stream"
                        : "gram: Cholesky failed (Gram matrix not positive definite), fell back "
                          "to stream";
    strategy = RFactorStrategy::kStream;
  }
  switch (strategy) {
    case RFactorStrategy::kDenseQr:
    case RFactorStrategy::kStream:
      // H = L Q^T  <=>  H^T = Q R with L = R^T, R folded from the windows a chunk at a time.
      out.L = stream_upper(source,
                           s,
                           threads,
                           chunk_samples,
                           comm,
                           strategy == RFactorStrategy::kDenseQr ? kRankDrop : 0)
                  .transpose();
      if (!comm.root()) out.L.resize(0, 0);
      break;
    case RFactorStrategy::kGram:
    case RFactorStrategy::kAuto:
      throw std::logic_error("r_factor: unresolved strategy (bug in locoid)");
  }
  normalize_signs(out.L);
  out.used = strategy;
  out.factor_seconds += clock.lap();
  return out;
}

}  // namespace locoid
