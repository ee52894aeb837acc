/// @file
/// The built-in battery of `locoid suite` (embedded defaults, fixed seeds): exactness on
/// noise-free data, consistency under noise (sweeps over N and SNR), multi-dataset against
/// concatenation, feedthrough off, the B/D and x0 method variants, order selection, the
/// stability methods, output-only oscillators and, when the data folder is there, DaISy's real
/// records against SLICOT's published results and the Bandai walks. One file per group
/// (groups.hpp).
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "suite/case.hpp"

namespace locoid::suite {

/// What a group says about its cases besides adding them, one line each (e.g. a real-data case
/// left out because its files are absent). suite::run prints them as "locoid: note: ...".
using Notes = std::vector<std::string>;

/// The note of real-data cases left out because `what` (e.g. "the Bandai walks") is not in
/// `folder` under the data folder, or there is no data folder: one line that names the cases,
/// says where the files were looked for and how to get them (scripts/fetch_data.sh).
std::string missing_data_note(const std::string& cases,
                              const std::string& what,
                              const std::optional<std::filesystem::path>& data_dir,
                              const std::filesystem::path& folder);

/// The battery as the groups build it.
struct Battery {
  /// The shared data folder (daisy/, mocap/); no real-data cases without it.
  std::optional<std::filesystem::path> data_dir;
  std::vector<SuiteCase> cases;  ///< in the order the groups added them
  Notes notes;                   ///< every group's notes, in the same order
};

/// Every built-in case, in a fixed order; the ones marked quick form `locoid suite --quick`.
Battery builtin_battery(const std::optional<std::filesystem::path>& data_dir = std::nullopt);

}  // namespace locoid::suite
