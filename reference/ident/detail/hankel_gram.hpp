/// @file
/// H H^T of the stacked block-Hankel matrix from lagged correlations (../shared/DESIGN.md section
/// 7): O(N (m+p) r) flops instead of the O(N r^2) of a product of the Hankel matrix with itself.
#pragma once

#include <Eigen/Core>
#include <cstddef>
#include <span>
#include <vector>

#include "reference/ident/communicator.hpp"
#include "reference/ident/sample_source.hpp"
#include "reference/ident/state_space.hpp"

namespace locoid::detail {

/// G = H H^T, r x r, for H = [U_f; U_p; Y_p; Y_f] over all experiments side by side.
/// Every row of H is a signal z_c (z = [u; y]) at an offset o in [0, 2s), so
///   G[(c1,o1),(c2,o2)] = sum_j sum_{k < K_j} z_c1(k + o1) z_c2(k + o2)
/// is a lagged correlation. For each lag d = o2 - o1 >= 0 the o1 = 0 term is
/// Z(:, 0:K) Z(:, d:d+K)^T; each later o1 follows from the previous by removing the sample that
/// leaves the window and adding the one that enters it. The o1 = 0 products of all lags run as one
/// GEMM per block of 64 windows against a lag-stacked copy of the block. Experiments are summed
/// with their own windows, so no window straddles two. Precondition: as stacked_hankel_transposed.
/// `threads` > 1 splits the experiments between threads (detail::parallel_for), each summing its
/// own S, added in worker order.
/// The data is read from `source` in blocks of `chunk_samples` windows (each block's samples plus
/// the 2s - 1 that follow), so memory is O(r (m+p) + (m+p) chunk) besides G.
/// With several ranks each sums the lag products of its share of the windows (window_blocks)
/// and the boundary samples of the records whose first or last window it holds; these q x r and
/// 2 (2s - 1) q x J sums are added on rank 0 (comm.reduce_sum), which alone forms G: the other
/// ranks return an empty matrix. Only rank 0's G is the Gram matrix.
Eigen::MatrixXd hankel_gram(const SampleSource& source,
                            Eigen::Index s,
                            int threads,
                            Eigen::Index chunk_samples,
                            Communicator& comm);
/// The same on experiments in memory, with the default chunk.
Eigen::MatrixXd hankel_gram(std::span<const Experiment> experiments,
                            Eigen::Index s,
                            int threads = 1);

/// Windows first .. first + windows - 1 of one experiment: a unit of chunked, parallel work.
struct WindowBlock {
  std::size_t experiment;
  Eigen::Index first, windows;
};
/// The windows of rank `rank` of `ranks` in blocks of at most windows_per_block, in experiment
/// order: the windows of all experiments in a row, split into `ranks` equal consecutive shares
/// (so a long record's chunks can go to several ranks). Rank 0 of 1 gets all windows.
std::vector<WindowBlock> window_blocks(const SampleSource& source,
                                       Eigen::Index s,
                                       Eigen::Index windows_per_block,
                                       int rank = 0,
                                       int ranks = 1);

}  // namespace locoid::detail
