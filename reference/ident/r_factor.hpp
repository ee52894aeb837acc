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

/// Returns L, r x r lower triangular with r = 2s(m+p) and a non-negative diagonal (sign
/// normalized), for the row order [U_f; U_p; Y_p; Y_f].
/// Precondition: experiments validated by identify() (same m, p; each N_j >= 2s).
Eigen::MatrixXd r_factor(std::span<const Experiment> experiments,
                         Eigen::Index s,
                         RFactorStrategy strategy);

const char* to_string(RFactorStrategy strategy);

}  // namespace locoid
