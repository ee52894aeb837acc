/// @file
/// The "R factor" of multi-dataset PO-MOESP: the lower-triangular L of
/// [U_f; U_p; Y_p; Y_f] = L Q^T over all experiments' Hankel columns side by side (DESIGN.md 2.1).
/// Only L is needed; Q is never formed.
#pragma once

#include <Eigen/Core>
#include <span>

#include "reference/ident/state_space.hpp"

namespace locoid {

/// How L is computed. All strategies give the same L up to the signs of its columns.
enum class RFactorStrategy {
  kDenseQr,  ///< one LAPACK dgeqrf of the stacked, transposed Hankel matrix (K x r)
};

/// L with how it was obtained.
struct RFactor {
  Eigen::MatrixXd L;  ///< r x r lower triangular, r = 2s(m+p), diagonal >= 0
  RFactorStrategy used = RFactorStrategy::kDenseQr;
  double hankel_seconds = 0;  ///< building the Hankel data
  double factor_seconds = 0;  ///< the factorization itself
};

/// L for the row order [U_f; U_p; Y_p; Y_f], sign normalized (non-negative diagonal).
/// Precondition: experiments validated by identify() (same m, p; each N_j >= 2s).
RFactor r_factor(std::span<const Experiment> experiments, Eigen::Index s, RFactorStrategy strategy);

const char* to_string(RFactorStrategy strategy);

}  // namespace locoid
