/// @file
/// The built-in battery of `locoid suite` (embedded defaults, fixed seeds): exactness on
/// noise-free data, consistency under noise (sweeps over N and SNR), multi-dataset against
/// concatenation, order selection, feedthrough off, the B/D and x0 method variants, the
/// stability methods, output-only oscillators and, when the data folder is there, DaISy's real
/// records against SLICOT's published results.
#pragma once

#include <filesystem>
#include <optional>
#include <vector>

#include "cli/suite_case.hpp"

namespace locoid::cli {

/// What the battery depends on besides its embedded defaults.
struct CaseConfig {
  /// The shared data folder (daisy/, mocap/); no real-data cases without it.
  std::optional<std::filesystem::path> data_dir;
};

/// Every built-in case, in a fixed order; the ones marked quick form `locoid suite --quick`.
std::vector<SuiteCase> builtin_cases(const CaseConfig& config = {});

}  // namespace locoid::cli
