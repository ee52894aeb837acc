/// @file
/// The human-readable summary of a suite run printed on stdout.
#pragma once

#include <string>
#include <vector>

#include "suite/runner.hpp"

namespace locoid::suite {

/// One row per case and implementation: name, implementation, pass/FAIL, seconds, and each
/// judged score with its bound; failures are explained on the row below. Ends with a total line.
std::string summary_table(const std::vector<CaseResult>& results, double seconds);

}  // namespace locoid::suite
