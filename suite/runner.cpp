#include "suite/runner.hpp"

#include <fnmatch.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <exception>
#include <sstream>
#include <stdexcept>

#include "metrics/model_scores.hpp"
#include "suite/elapsed.hpp"

namespace locoid::suite {
namespace {

std::string format_number(double value) {
  std::ostringstream out;
  out.precision(3);
  out << value;
  return out.str();
}

const RunRecord* find_run(const CaseOutcome& outcome, const std::string& label) {
  for (const RunRecord& run : outcome.runs)
    if (run.label == label && run.end == RunEnd::kCompleted) return &run;
  return nullptr;
}

/// "<label>.markov_rel_diff_to_reference" for each compared run of every implementation that has
/// it, measured against the reference's model of the same run.
void add_reference_agreement(const SuiteCase& c, std::vector<ImplementationResult>& results) {
  const ImplementationResult* reference = nullptr;
  for (const ImplementationResult& r : results)
    if (r.implementation == "reference") reference = &r;
  if (reference == nullptr) return;
  for (const std::string& label : c.compared_runs) {
    const RunRecord* ours = find_run(reference->outcome, label);
    if (ours == nullptr) continue;
    const std::string key = (label.empty() ? "" : label + ".") + "markov_rel_diff_to_reference";
    for (ImplementationResult& r : results) {
      const RunRecord* theirs = find_run(r.outcome, label);
      if (theirs == nullptr) continue;
      try {
        r.outcome.scores[key] =
            &r == reference ? 0.0 : metrics::markov_rel_error(ours->model, theirs->model);
      } catch (const std::exception& e) {  // a model of other m or p: the score stays absent
        r.failures.push_back(key + ": " + e.what());
      }
    }
  }
}

}  // namespace

const char* to_string(RunEnd end) {
  switch (end) {
    case RunEnd::kCompleted:
      return "completed";
    case RunEnd::kFailed:
      return "failed";
    case RunEnd::kTimedOut:
      return "timed_out";
    case RunEnd::kInternalError:
      return "internal_error";
  }
  return "unknown";
}

const char* to_string(Verdict verdict) {
  switch (verdict) {
    case Verdict::kPassed:
      return "passed";
    case Verdict::kMissed:
      return "missed";
    case Verdict::kErrored:
      return "errored";
    case Verdict::kNotRun:
      return "not_run";
  }
  return "unknown";
}

std::string run_name(const std::string& case_name, const std::string& label) {
  return "run '" + (label.empty() ? std::string("default") : label) + "' of " + case_name;
}

bool is_internal_error(const std::exception& e) {
  return dynamic_cast<const std::logic_error*>(&e) != nullptr &&
         dynamic_cast<const std::invalid_argument*>(&e) == nullptr;
}

std::string why_not_run(const SuiteCase& c, const Implementation& implementation) {
  if (!c.reference_only || implementation.name == "reference") return "";
  return "reference-only options (the case asks for options only the reference is given: "
         "docs/suite.md, \"Which cases apply\")";
}

std::string trim_log(const std::string& text, std::size_t limit) {
  const std::size_t first = text.find_first_not_of(" \n\r\t");
  if (first == std::string::npos) return "";
  const std::string trimmed = text.substr(first, text.find_last_not_of(" \n\r\t") - first + 1);
  if (trimmed.size() <= limit) return trimmed;
  const std::size_t half = limit / 2;
  return trimmed.substr(0, half) + "\n[... " + std::to_string(trimmed.size() - 2 * half) +
         " bytes cut ...]\n" + trimmed.substr(trimmed.size() - half);
}

std::vector<const SuiteCase*> select_cases(const std::vector<SuiteCase>& cases,
                                           bool quick,
                                           const std::string& pattern) {
  std::vector<const SuiteCase*> selected;
  for (const SuiteCase& c : cases)
    if ((!quick || c.quick) &&
        (pattern.empty() || ::fnmatch(pattern.c_str(), c.name.c_str(), 0) == 0))
      selected.push_back(&c);
  if (selected.empty())
    throw std::invalid_argument("--cases: no " + std::string(quick ? "quick " : "") +
                                "case matches '" + pattern +
                                "' (hint: `locoid suite --list` shows the names; use a glob "
                                "such as 'exactness/*')");
  return selected;
}

std::vector<std::string> check_thresholds(
    std::span<const Threshold> thresholds,
    const std::map<std::string, double>& scores,
    const std::map<std::string, std::string>& not_comparable) {
  std::vector<std::string> failures;
  for (const Threshold& t : thresholds) {
    if (not_comparable.count(t.score)) continue;
    const auto found = scores.find(t.score);
    if (found == scores.end()) {
      failures.push_back(t.score + " was not computed");
      continue;
    }
    const double value = found->second;
    if (std::isnan(value))
      failures.push_back(t.score + " is NaN");
    else if (t.min && !(value >= *t.min))
      failures.push_back(t.score + " = " + format_number(value) + " < " + format_number(*t.min));
    else if (t.max && !(value <= *t.max))
      failures.push_back(t.score + " = " + format_number(value) + " > " + format_number(*t.max));
  }
  return failures;
}

std::vector<CaseResult> run_suite(std::span<const SuiteCase* const> cases,
                                  std::span<const Implementation> implementations,
                                  const SuiteProgress& progress,
                                  std::span<const std::string> judged) {
  auto is_judged = [judged](const std::string& name) {
    return judged.empty() || std::find(judged.begin(), judged.end(), name) != judged.end();
  };
  std::vector<CaseResult> results;
  for (std::size_t i = 0; i < cases.size(); ++i) {
    const SuiteCase& c = *cases[i];
    CaseResult result;
    result.suite_case = &c;
    for (const Implementation& implementation : implementations) {
      const std::string reason = why_not_run(c, implementation);
      if (!reason.empty()) {
        result.not_run.push_back({implementation.name, is_judged(implementation.name), reason});
        continue;
      }
      result.applies_to.push_back(implementation.name);
      if (progress) progress(i, cases.size(), c.name + " on " + implementation.name);
      ImplementationResult r;
      r.implementation = implementation.name;
      r.judged = is_judged(implementation.name);
      const auto start = std::chrono::steady_clock::now();
      try {
        r.outcome = c.run(implementation);
      } catch (const std::exception& e) {
        const bool internal = is_internal_error(e);
        r.end = internal ? RunEnd::kInternalError : RunEnd::kFailed;
        r.errors = {internal ? std::string("internal error: ") + e.what() + " (please report)"
                             : std::string("the run failed: ") + e.what()};
      }
      // The runs that gave no model, worst first in `end`, each named with its case and label.
      for (const RunRecord& run : r.outcome.runs) {
        if (run.end == RunEnd::kCompleted) continue;
        r.end = std::max(r.end, run.end);
        const std::string what = run.end == RunEnd::kInternalError
                                     ? "internal error: " + run.message + " (please report)"
                                     : run.message;
        r.errors.push_back(run_name(c.name, run.label) +
                           (run.end == RunEnd::kTimedOut ? " timed out: " : " failed: ") + what);
      }
      r.failures = r.errors;
      r.seconds = seconds_since(start);
      if (implementation.take_stderr) r.stderr_text = trim_log(implementation.take_stderr());
      result.implementations.push_back(std::move(r));
    }
    add_reference_agreement(c, result.implementations);
    result.all_passed = true;
    bool judged_ran = false, judged_missed = false, judged_errored = false;
    for (ImplementationResult& r : result.implementations) {
      // A case that threw produced nothing: its one failure says why, without a "was not
      // computed" line per threshold. After a failed run the misses are listed too: the
      // finished runs were scored.
      if (r.outcome.runs.size() > 0 || r.errors.empty()) {
        const std::vector<std::string> missed =
            check_thresholds(c.thresholds, r.outcome.scores, r.outcome.not_comparable);
        r.failures.insert(r.failures.end(), missed.begin(), missed.end());
      }
      r.passed = r.failures.empty();
      r.verdict = r.passed                      ? Verdict::kPassed
                  : r.end != RunEnd::kCompleted ? Verdict::kErrored
                                                : Verdict::kMissed;
      for (const std::string& f : r.failures) r.message += (r.message.empty() ? "" : "; ") + f;
      result.all_passed = result.all_passed && r.passed;
      if (!r.judged) continue;
      judged_ran = true;
      judged_missed = judged_missed || r.verdict == Verdict::kMissed;
      judged_errored = judged_errored || r.verdict == Verdict::kErrored;
    }
    result.verdict = !judged_ran      ? Verdict::kNotRun
                     : judged_errored ? Verdict::kErrored
                     : judged_missed  ? Verdict::kMissed
                                      : Verdict::kPassed;
    result.passed = result.verdict == Verdict::kPassed;
    results.push_back(std::move(result));
  }
  if (progress) progress(cases.size(), cases.size(), "");
  return results;
}

}  // namespace locoid::suite
