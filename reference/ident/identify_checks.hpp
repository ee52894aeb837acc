/// @file
/// The preconditions of identify(), checked in every build type (std::invalid_argument).
#pragma once

#include <span>

#include "reference/ident/identify.hpp"

namespace locoid::detail {

/// Throws unless the experiments are non-empty, agree in m and p, have m >= 1 and p >= 1, and
/// hold only finite values.
void check_experiments(std::span<const Experiment> experiments);

/// Throws unless s >= 2, n < s (when n is fixed), every N_j >= 2s and K >= 2s(m+p).
void check_dimensions(std::span<const Experiment> experiments, Eigen::Index s, Eigen::Index order);

}  // namespace locoid::detail
