/// @file
/// Runs the selected cases of the battery for each implementation that applies and judges the
/// thresholds.
#pragma once

#include <cstddef>
#include <exception>
#include <functional>
#include <span>
#include <string>
#include <vector>

#include "suite/case.hpp"

namespace locoid::suite {

/// The verdict of one implementation on one case, or of the judged ones on a case. "Not run" is
/// never a pass: a case no judged implementation ran passes for nobody.
enum class Verdict {
  kPassed,   ///< every threshold held (those not comparable for it are not judged)
  kMissed,   ///< every run gave a model, and a threshold missed
  kErrored,  ///< a run or the case gave no model (failed, timed out, internal error)
  kNotRun,   ///< the implementation did not run the case (NotRun::reason says why)
};

/// "passed", "missed", "errored", "not_run" (results.json's `verdict`).
const char* to_string(Verdict verdict);

/// What one implementation made of one case.
struct ImplementationResult {
  std::string implementation;
  /// kCompleted when every run gave a model; else the worst run's end, or how the case itself
  /// ended when it threw outside a run.
  RunEnd end = RunEnd::kCompleted;
  CaseOutcome outcome;  ///< the runs that finished stay even when another one failed
  double seconds = 0;
  bool passed = false;
  Verdict verdict = Verdict::kMissed;  ///< kPassed, kMissed or kErrored: it ran the case
  bool judged = true;  ///< its verdict counts (--judge); false: a comparison, reported only
  /// One line per error (a run that gave no model, naming the case, the run and, for a
  /// timeout, the limit), then one per missed threshold.
  std::vector<std::string> failures;
  std::vector<std::string> errors;  ///< the error lines of `failures`
  std::string message;              ///< the failures joined
  std::string stderr_text;          ///< an external command's output during the case, trimmed
};

/// An implementation of the run that did not run a case, and why.
struct NotRun {
  std::string implementation;
  bool judged = true;
  std::string reason;  ///< e.g. "reference-only options: ..." (why_not_run)
};

struct CaseResult {
  const SuiteCase* suite_case = nullptr;  ///< owned by the caller's case list
  std::vector<std::string> applies_to;    ///< the implementations that ran it
  std::vector<ImplementationResult> implementations;
  std::vector<NotRun> not_run;  ///< every other implementation of the run
  /// The judged implementations' verdict: kNotRun when none of them ran it; else kErrored if one
  /// errored, kMissed if one missed, kPassed when every judged one that ran it passed.
  Verdict verdict = Verdict::kNotRun;
  bool passed = false;      ///< verdict == kPassed
  bool all_passed = false;  ///< every implementation that ran it passed, comparisons included
};

/// The cases marked quick (when `quick`) whose names match the glob `pattern` (fnmatch; empty
/// matches all). Throws std::invalid_argument if nothing matches.
std::vector<const SuiteCase*> select_cases(const std::vector<SuiteCase>& cases,
                                           bool quick,
                                           const std::string& pattern);

/// One line per threshold that `scores` misses (absent, NaN or out of bounds). Thresholds on a
/// score in `not_comparable` are not judged.
std::vector<std::string> check_thresholds(
    std::span<const Threshold> thresholds,
    const std::map<std::string, double>& scores,
    const std::map<std::string, std::string>& not_comparable = {});

/// The project's error contract (README, "Exit codes"): std::invalid_argument is bad input; any
/// other std::logic_error is a bug in locoid (an internal error); every other exception is a
/// failure of the data, the files or an external command.
bool is_internal_error(const std::exception& e);

/// Why `implementation` does not run `c`, or "" when it does (reference-only cases run on
/// "reference" alone).
std::string why_not_run(const SuiteCase& c, const Implementation& implementation);

/// Called before each implementation runs a case, with the cases done so far, the case count
/// and "CASE on IMPLEMENTATION", and once when all are done (done == total, running "").
using SuiteProgress =
    std::function<void(std::size_t done, std::size_t total, const std::string& running)>;

/// Keeps the first and last `limit` / 2 bytes of `text` (whitespace-trimmed), with a marker
/// saying how much was cut in between.
std::string trim_log(const std::string& text, std::size_t limit = 4096);

/// Runs every case for every implementation that applies. A run that gives no model fails that
/// run only (run_variant, cases/builders.hpp): the case's other runs stay. An exception that
/// escapes a case fails that case for that implementation only. RunEnd says which kind of
/// failure it was. After all implementations ran a case, the compared_runs scores
/// (markov_rel_diff_to_reference) are added, then the thresholds judged. `judged` names the
/// implementations whose verdicts make CaseResult::verdict (empty: all of them); those that do not
/// run a case are listed in its `not_run`.
std::vector<CaseResult> run_suite(std::span<const SuiteCase* const> cases,
                                  std::span<const Implementation> implementations,
                                  const SuiteProgress& progress,
                                  std::span<const std::string> judged = {});

/// "run 'LABEL' of CASE" ("run 'default'" for an unlabelled run): how messages name a run.
std::string run_name(const std::string& case_name, const std::string& label);

}  // namespace locoid::suite
