/// @file
/// Block Hankel matrices of several experiments placed side by side (../shared/DESIGN.md 2.1): each
/// experiment contributes its own K_j = N_j - 2s + 1 columns and no column spans two experiments.
#pragma once

#include <Eigen/Core>
#include <span>

#include "reference/ident/state_space.hpp"

namespace locoid {

/// Hankel columns of one experiment: N - 2s + 1 (0 when N < 2s).
Eigen::Index hankel_columns(Eigen::Index samples, Eigen::Index s);

/// Rows first .. first + out.rows() - 1 of one experiment's H^T (the windows starting at those
/// samples), in the column layout of stacked_hankel_transposed. out is count x 2s(m+p).
void hankel_rows_transposed(const Experiment& experiment,
                            Eigen::Index s,
                            Eigen::Index first,
                            Eigen::Ref<Eigen::MatrixXd> out);

/// The transpose of H = [U_f; U_p; Y_p; Y_f] over all experiments: K x r with K = sum_j K_j and
/// r = 2s(m+p). Row k of experiment j's slice is [u(k+s) .. u(k+2s-1), u(k) .. u(k+s-1),
/// y(k) .. y(k+s-1), y(k+s) .. y(k+2s-1)] (each sample a column vector, stacked).
/// The transposed (tall) form is what dgeqrf factors fastest.
/// Precondition: every experiment has the same m and p and N_j >= 2s.
Eigen::MatrixXd stacked_hankel_transposed(std::span<const Experiment> experiments, Eigen::Index s);

}  // namespace locoid
