/// @file
/// The groups of built-in cases that live in their own files (suite_cases_<group>.cpp); each
/// appends its cases to the battery in a fixed order.
#pragma once

#include <filesystem>
#include <vector>

#include "cli/suite_case.hpp"

namespace locoid::cli {

/// Markov error against the SNR at fixed N (suite_cases_noise.cpp).
void add_snr_sweep_cases(std::vector<SuiteCase>& cases);

/// Output-only oscillators, m = 0 (suite_cases_output_only.cpp).
void add_output_only_cases(std::vector<SuiteCase>& cases);

/// DaISy's CD player arm and power plant against SLICOT's published results, from
/// data_dir/daisy (suite_cases_daisy.cpp). Adds nothing when the files are absent.
void add_daisy_cases(std::vector<SuiteCase>& cases, const std::filesystem::path& data_dir);

}  // namespace locoid::cli
