/// @file
/// One run of the validation suite, what `locoid suite` does (docs/suite.md): builds the
/// battery (cases/battery.hpp), runs the selected cases on `reference`, `slicot` and every
/// external implementation, writes OUT/results.json (docs/results_schema.md), prints a summary
/// table on stdout, compares with the baseline, renders OUT/index.html (reports/render_report.py)
/// and prints how to open it. Notes go to stderr, progress to SuiteOptions::progress.
#pragma once

#include <string>
#include <vector>

#include "suite/case.hpp"
#include "suite/runner.hpp"

namespace locoid::suite {

/// The suite's settings, one field per flag of `locoid suite` (every field has a default, so that
/// `{.cases = "exactness/*", .list = true}` names only what differs).
struct SuiteOptions {
  std::string output = "reports/out";   ///< the directory for results.json and index.html
  std::string cases = {};               ///< glob on the case names; empty: every case
  std::vector<std::string> impls = {};  ///< external implementations, NAME=COMMAND each
  /// Implementations given as objects (in_process.hpp: the Python package's functions), run
  /// after the --impl ones and, like them, judged by default.
  std::vector<Implementation> in_process = {};
  std::string data = {};           ///< real data folder; empty: data_folder.hpp's search order
  bool no_data = false;            ///< no real-data cases, whatever `data` says
  std::string baseline = {};       ///< a results.json to compare every score with; empty: none
  std::string save_baseline = {};  ///< also write this run as a baseline there; empty: not
  double impl_timeout = 60;        ///< seconds per identification of an external implementation
  /// The implementations whose verdicts set the exit status (--judge, comma list); empty: the
  /// `impls` and `in_process` ones when there are any, else "reference". The others are
  /// comparisons, reported only.
  std::vector<std::string> judge = {};
  /// Keep the dataset, model and log of every external run that failed here, with the command
  /// that reruns it (--keep-failed); empty: removed.
  std::string keep_failed = {};
  bool quick = false;  ///< only the cases marked quick
  bool list = false;   ///< print the selected cases and stop
  /// Told before each run and at the end (runner.hpp); `locoid suite` draws it on a terminal
  /// (cli/progress.hpp). Empty: nothing is told.
  SuiteProgress progress = {};
};

/// How a run ended; `locoid suite` exits with 0, 1 and 3 for them.
enum class SuiteVerdict {
  kPassed,  ///< with a baseline: no regression; without: every judged result passed (or --list)
  /// A regression of any implementation against the baseline, or without one a judged
  /// implementation that missed a threshold or failed a run.
  kFailed,
  kInternalError,  ///< a run hit a bug in locoid (runner.hpp, RunEnd::kInternalError)
};

struct SuiteRunResult {
  SuiteVerdict verdict = SuiteVerdict::kPassed;
  std::string message;  ///< one line saying why, unless kPassed
};

/// Runs the suite. Options and files are checked first, so that a bad one fails at once, before
/// the long run: throws std::invalid_argument (bad option values, an --impl given twice, no case
/// matching `cases`) or std::runtime_error (a missing --data folder, an unreadable baseline, an
/// output directory that cannot be created, a --judge name that is not an implementation of the
/// run). A case that fails is a verdict, not an exception.
SuiteRunResult run(const SuiteOptions& options);

}  // namespace locoid::suite
