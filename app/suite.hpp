/// @file
/// `suite`: one run of the validation suite (suite/run.hpp, docs/suite.md). What `locoid suite`
/// (cli/) and locoid.suite.run (python/, with Python functions as in-process implementations in
/// the options) run.
#pragma once

#include <string>

#include "suite/run.hpp"

namespace locoid::app {

struct SuiteRequest {
  suite::SuiteOptions options = {};
};

struct SuiteResult {
  suite::SuiteVerdict verdict = suite::SuiteVerdict::kPassed;
  std::string message = {};  ///< one line saying why, unless kPassed

  /// "passed", "failed" or "internal_error" (locoid.suite.run's verdict status).
  const char* status() const;
};

/// Runs the suite: writes OUT/results.json and the report, prints the summary table. Throws what
/// suite::run throws for bad options or files; a case that fails is a verdict, not an exception.
SuiteResult run_suite(const SuiteRequest& request);

}  // namespace locoid::app
