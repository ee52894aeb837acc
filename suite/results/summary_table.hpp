/// @file
/// The human-readable summary of a suite run printed on stdout.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "suite/results/verdict_counts.hpp"
#include "suite/runner.hpp"

namespace locoid::suite {

/// Scores a summary row shows at most (judged first, then reported); the row says how many more
/// results.json holds.
inline constexpr std::size_t kSummaryScores = 12;

/// One row per case and implementation that ran it, and per judged implementation that did not:
/// name, implementation, result, seconds, and the judged and reported scores (at most
/// kSummaryScores; one not comparable for it is marked so); failures are explained on the row
/// below. The result of a judged implementation is pass, FAIL (a missed threshold), ERROR (a run
/// or the case gave no model) or "not run" (the reason on the row); of a comparison pass, miss or
/// error. Then one line per implementation with its four counts (`counts`, judged ones first), and
/// a total line naming the judged implementations: nothing is cut, however many there are.
std::string summary_table(const std::vector<CaseResult>& results,
                          double seconds,
                          const std::vector<VerdictCounts>& counts);

}  // namespace locoid::suite
