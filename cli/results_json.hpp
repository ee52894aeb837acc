/// @file
/// results.json of `locoid suite` (schema "locoid-suite-results", version 1):
///
///   { schema, schema_version, generated_by, machine {hostname, nproc, openblas_num_threads,
///     date_utc, compiler}, run {quick, cases_pattern, seconds},
///     summary {cases, passed, failed},
///     cases: [ { name, group, description, parameters, thresholds [{score, min, max}], reported
///     [score names],
///                passed,
///                implementations: [ { implementation, passed, message, failures, seconds,
///                                     scores {name: number|null},
///                                     runs: [ {label, order, block_rows, status, message,
///                                              singular_values, stage_seconds {...}, scores} ] } ]
///                                              } ] }
///
/// Each case lists its implementations, so other identifiers, baselines and plots can be added
/// beside "reference" without changing the schema version.
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "cli/suite_runner.hpp"

namespace locoid::cli {

inline constexpr int kResultsSchemaVersion = 1;

struct SuiteRunInfo {
  bool quick = false;
  std::string cases_pattern;
  double seconds = 0;
};

/// hostname, nproc, OPENBLAS_NUM_THREADS (null when unset), the current UTC date, the compiler.
nlohmann::json machine_json();

nlohmann::json results_json(const std::vector<CaseResult>& results, const SuiteRunInfo& info);

}  // namespace locoid::cli
