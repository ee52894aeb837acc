/// @file
/// results.json of `locoid suite` (schema "locoid-suite-results"; the fields are documented in
/// docs/results_schema.md, which also lists what changed in each schema version).
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "suite/runner.hpp"

namespace locoid::suite {

inline constexpr int kResultsSchemaVersion = 4;

struct SuiteRunInfo {
  bool quick = false;
  std::string cases_pattern = {};
  double seconds = 0;
  std::vector<Implementation> implementations = {};  ///< name and command of each
  std::string data_dir = {};                         ///< empty: no real-data cases
  double impl_timeout_seconds = 0;
  std::vector<std::string> judged = {};  ///< the implementations whose verdicts set the exit status
  std::string keep_failed = {};          ///< the --keep-failed directory; empty: none
  nlohmann::json baseline = {};          ///< the baseline comparison (baseline.hpp), or null
};

/// hostname, nproc, OPENBLAS_NUM_THREADS (null when unset), the current UTC date, the compiler.
nlohmann::json machine_json();

nlohmann::json results_json(const std::vector<CaseResult>& results, const SuiteRunInfo& info);

}  // namespace locoid::suite
