/// @file
/// Where `locoid suite` looks for the real data (daisy/, mocap/; docs/data.md) when --data is not
/// given, in this order:
///   1. $LOCOID_DATA, when it is set; then nothing else (a folder named there but absent means no
///      real data, so that one variable points a run at another folder or at none);
///   2. ../shared/data beside the source tree the binary was built from (the team's folder);
///   3. $XDG_DATA_HOME/locoid/data, by default ~/.local/share/locoid/data: where
///      scripts/fetch_data.sh puts the data.
/// The first folder that exists is the data folder.
#pragma once

#include <filesystem>
#include <optional>
#include <vector>

namespace locoid::suite {

/// The folders of the search order above, first to last (those that do not exist included).
std::vector<std::filesystem::path> data_folder_candidates();

/// The first candidate that is a directory, or nullopt.
std::optional<std::filesystem::path> find_data_folder();

}  // namespace locoid::suite
