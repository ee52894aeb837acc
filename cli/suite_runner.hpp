/// @file
/// Runs the selected cases of the battery for each implementation and judges the thresholds.
#pragma once

#include <cstddef>
#include <functional>
#include <span>
#include <string>
#include <vector>

#include "cli/suite_case.hpp"

namespace locoid::cli {

/// What one implementation made of one case.
struct ImplementationResult {
  std::string implementation;
  CaseOutcome outcome;
  double seconds = 0;
  bool passed = false;
  std::vector<std::string> failures;  ///< one line per missed threshold
  std::string message;                ///< the failures joined, or the exception that ended the run
};

struct CaseResult {
  const SuiteCase* suite_case = nullptr;  ///< owned by the caller's case list
  std::vector<ImplementationResult> implementations;
  bool passed = false;  ///< every implementation passed
};

/// The cases marked quick (when `quick`) whose names match the glob `pattern` (fnmatch; empty
/// matches all). Throws std::invalid_argument if nothing matches.
std::vector<const SuiteCase*> select_cases(const std::vector<SuiteCase>& cases,
                                           bool quick,
                                           const std::string& pattern);

/// One line per threshold that `scores` misses (absent, NaN or out of bounds).
std::vector<std::string> check_thresholds(std::span<const Threshold> thresholds,
                                          const std::map<std::string, double>& scores);

/// Called after each case: (1-based index, count, case, seconds since the suite started).
using SuiteProgress = std::function<void(std::size_t, std::size_t, const SuiteCase&, double)>;

/// Runs every case for every implementation. An exception inside a case fails that case only.
std::vector<CaseResult> run_suite(std::span<const SuiteCase* const> cases,
                                  std::span<const Implementation> implementations,
                                  const SuiteProgress& progress);

}  // namespace locoid::cli
