/// @file
/// The "R factor" of multi-dataset PO-MOESP: the lower-triangular L of
/// [U_f; U_p; Y_p; Y_f] = L Q^T over all experiments' Hankel columns side by side
/// (../shared/DESIGN.md 2.1, section 7 for the cost model). Only L is needed; Q is never formed.
#pragma once

#include <Eigen/Core>
#include <array>
#include <span>
#include <string>

#include "reference/enum_names.hpp"
#include "reference/ident/communicator.hpp"
#include "reference/ident/sample_source.hpp"
#include "reference/ident/state_space.hpp"

namespace locoid {

/// How L is computed. All strategies give the same L (non-negative diagonal) up to rounding.
enum class RFactorStrategy {
  kDenseQr,  ///< kStream's fold that drops a chunk's columns once their residual is at rounding
             ///< level (fold_rows_to_rank): noise-free data cost O(K r rank), not O(K r^2)
  kStream,   ///< windows folded in chunks into a running R with dtpqrt: O(r^2 + r chunk) memory
  kGram,     ///< H H^T from lagged correlations, then Cholesky; falls back to kStream when that
             ///< is unsafe (not positive definite, or reciprocal condition below 1e-13)
  kAuto,     ///< the fastest safe choice: kGram with its fallback
};
/// The one spelling of each strategy: to_string, --rfactor, the model file, JSON.
constexpr std::array<EnumName<RFactorStrategy>, 4> enum_names(RFactorStrategy) {
  return {{{RFactorStrategy::kDenseQr, "qr"},
           {RFactorStrategy::kStream, "stream"},
           {RFactorStrategy::kGram, "gram"},
           {RFactorStrategy::kAuto, "auto"}}};
}

/// L with how it was obtained.
struct RFactor {
  Eigen::MatrixXd L;  ///< r x r lower triangular, r = 2s(m+p), diagonal >= 0
  RFactorStrategy used = RFactorStrategy::kDenseQr;  ///< the strategy that produced L
  std::string note;                                  ///< why a fallback happened; empty otherwise
  double hankel_seconds = 0;  ///< building the Hankel data (or the correlations)
  double factor_seconds = 0;  ///< the factorization itself
};

/// L for the row order [U_f; U_p; Y_p; Y_f], sign normalized (non-negative diagonal).
/// `threads` > 1 splits the windows of kStream and kDenseQr between threads, each folding its own
/// factor, and merges the factors at the end; for kGram it splits the experiments' correlations
/// (BLAS threads are set by OPENBLAS_NUM_THREADS, separately). Precondition: experiments validated
/// by identify() (same m, p; each N_j >= 2s).
RFactor r_factor(std::span<const Experiment> experiments,
                 Eigen::Index s,
                 RFactorStrategy strategy,
                 int threads = 1);
/// The same, reading the data from `source` in blocks of `chunk_samples` windows: kGram and
/// kStream and kDenseQr hold O(r^2 + r chunk) at a time whatever N is.
/// With several ranks (communicator.hpp) each reads its share of the windows: gram sums the
/// correlations on rank 0, stream and qr merge the ranks' factors by combine_triangular; only rank
/// 0's L is the factor (the other ranks' is empty), `used` and `note` are the same on every rank.
RFactor r_factor(const SampleSource& source,
                 Eigen::Index s,
                 RFactorStrategy strategy,
                 int threads,
                 Eigen::Index chunk_samples,
                 Communicator& comm);

inline const char* to_string(RFactorStrategy strategy) { return enum_name(strategy); }

}  // namespace locoid
