/// @file
/// The suite's locomotion cases (issue 5): learn the locomotion model, drive it with a held-out
/// capture's pelvis trajectory and judge the joint-angle error and footskate against the
/// baselines of `locoid eval`. "locomotion/procedural" uses procedural trials
/// (synthetic/walker.hpp); "locomotion/bandai" the Bandai walks of data_dir/mocap, and is left
/// out of the battery (with a note on stderr) when they are absent. Each fills
/// CaseOutcome::plots["locomotion"] (docs/results_schema.md).
#pragma once

#include <filesystem>
#include <optional>
#include <vector>

#include "cli/suite_case.hpp"

namespace locoid::cli {

/// The locomotion cases, in a fixed order.
std::vector<SuiteCase> locomotion_cases(const std::optional<std::filesystem::path>& data_dir);

}  // namespace locoid::cli
