/// @file
/// The preconditions of identify(), checked in every build type (std::invalid_argument).
#pragma once

#include <span>

#include "reference/ident/identify.hpp"

namespace locoid::detail {

/// locoid::check_experiments (experiment_checks.hpp) with who = "identify".
void check_experiments(std::span<const Experiment> experiments);

/// Throws unless the source has at least one experiment and p >= 1.
void check_source(const SampleSource& source);

/// Throws on option values that no data can make valid: s = 1 or s < 0, n < 0, n >= s (both
/// fixed), a margin outside [0, 1), threads outside [1, 256], chunk_samples < 1. Checked before
/// any data are read or any stage runs.
void check_option_values(const IdentifyOptions& options);

/// check_option_values, and the options that do not fit the data: eq. (11) with m = 0.
void check_options(const SampleSource& source, const IdentifyOptions& options);

/// Throws unless s >= 2, n < s (when n is fixed), every N_j >= 2s and K >= 2s(m+p).
void check_dimensions(const SampleSource& source, Eigen::Index s, Eigen::Index order);

}  // namespace locoid::detail
