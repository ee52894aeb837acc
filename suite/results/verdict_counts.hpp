/// @file
/// How many cases each implementation of a suite run passed, missed, errored or did not run: what
/// the summary line, results.json's `summary.implementations` and the report's headline show.
#pragma once

#include <cstddef>
#include <map>
#include <span>
#include <string>
#include <vector>

#include "suite/runner.hpp"

namespace locoid::suite {

struct VerdictCounts {
  std::string implementation;
  bool judged = false;
  std::size_t passed = 0, missed = 0, errored = 0, not_run = 0;
  std::map<std::string, std::size_t> not_run_reasons;  ///< NotRun::reason -> cases

  std::size_t ran() const { return passed + missed + errored; }
};

/// One entry per implementation of `names` (the run's, in its order), counted over `results`.
std::vector<VerdictCounts> count_verdicts(const std::vector<CaseResult>& results,
                                          std::span<const std::string> names,
                                          std::span<const std::string> judged);

/// "mine: 2 passed, 1 missed, 0 errored, 3 not run": every count, so that no state is left to be
/// guessed (a case not run is never a pass).
std::string counts_text(const VerdictCounts& counts);

/// The judged implementations that ran none of the cases, each as "NAME ran none of the K cases
/// (K REASON)", the reasons cut before their parenthesis; empty when every judged one ran one.
std::vector<std::string> judged_that_ran_nothing(std::span<const VerdictCounts> counts);

}  // namespace locoid::suite
