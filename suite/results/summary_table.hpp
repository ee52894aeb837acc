/// @file
/// The human-readable summary of a suite run printed on stdout.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "suite/runner.hpp"

namespace locoid::suite {

/// Scores a summary row shows at most (judged first, then reported); the row says how many more
/// results.json holds.
inline constexpr std::size_t kSummaryScores = 12;

/// One row per case and implementation: name, implementation, result, seconds, and the judged
/// and reported scores (at most kSummaryScores); failures are explained on the row below. The
/// result of a judged implementation is pass, FAIL (a missed threshold) or ERROR (a run or the case
/// gave no model); of a comparison pass, miss or error. Ends with a total line that names the
/// judged implementations and the comparisons' failed cases.
std::string summary_table(const std::vector<CaseResult>& results,
                          double seconds,
                          const std::vector<std::string>& judged);

}  // namespace locoid::suite
