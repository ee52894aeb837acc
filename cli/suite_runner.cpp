#include "cli/suite_runner.hpp"

#include <fnmatch.h>

#include <chrono>
#include <cmath>
#include <exception>
#include <sstream>
#include <stdexcept>

namespace locoid::cli {
namespace {

double seconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

std::string format_number(double value) {
  std::ostringstream out;
  out.precision(3);
  out << value;
  return out.str();
}

}  // namespace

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

std::vector<std::string> check_thresholds(std::span<const Threshold> thresholds,
                                          const std::map<std::string, double>& scores) {
  std::vector<std::string> failures;
  for (const Threshold& t : thresholds) {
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
                                  const SuiteProgress& progress) {
  const auto suite_start = std::chrono::steady_clock::now();
  std::vector<CaseResult> results;
  for (std::size_t i = 0; i < cases.size(); ++i) {
    const SuiteCase& c = *cases[i];
    CaseResult result;
    result.suite_case = &c;
    result.passed = true;
    for (const Implementation& implementation : implementations) {
      ImplementationResult r;
      r.implementation = implementation.name;
      const auto start = std::chrono::steady_clock::now();
      try {
        r.outcome = c.run(implementation);
        r.failures = check_thresholds(c.thresholds, r.outcome.scores);
      } catch (const std::exception& e) {
        r.failures = {std::string("the run failed: ") + e.what()};
      }
      r.seconds = seconds_since(start);
      r.passed = r.failures.empty();
      for (const std::string& f : r.failures) r.message += (r.message.empty() ? "" : "; ") + f;
      result.passed = result.passed && r.passed;
      result.implementations.push_back(std::move(r));
    }
    results.push_back(std::move(result));
    if (progress) progress(i + 1, cases.size(), c, seconds_since(suite_start));
  }
  return results;
}

}  // namespace locoid::cli
