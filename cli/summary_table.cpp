#include "cli/summary_table.hpp"

#include <algorithm>
#include <cstdio>
#include <sstream>

namespace locoid::cli {
namespace {

std::string scientific(double value) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.2g", value);
  return buffer;
}

/// "score=value" for every threshold of the case, e.g. "markov_rel_error=3.1e-14".
std::string judged_scores(const SuiteCase& c, const ImplementationResult& r) {
  std::string text;
  for (const Threshold& t : c.thresholds) {
    const auto found = r.outcome.scores.find(t.score);
    if (!text.empty()) text += "  ";
    text += t.score + "=" + (found == r.outcome.scores.end() ? "n/a" : scientific(found->second));
  }
  return text;
}

}  // namespace

std::string summary_table(const std::vector<CaseResult>& results, double seconds) {
  std::size_t width = 4;
  for (const CaseResult& r : results) width = std::max(width, r.suite_case->name.size());
  std::ostringstream out;
  char line[256];
  std::snprintf(line,
                sizeof line,
                "%-*s  %-10s %-6s %8s  %s\n",
                static_cast<int>(width),
                "case",
                "impl",
                "result",
                "seconds",
                "judged scores");
  out << line;
  std::size_t passed = 0;
  for (const CaseResult& c : results) {
    passed += c.passed ? 1 : 0;
    for (const ImplementationResult& r : c.implementations) {
      std::snprintf(line,
                    sizeof line,
                    "%-*s  %-10s %-6s %8.3f  ",
                    static_cast<int>(width),
                    c.suite_case->name.c_str(),
                    r.implementation.c_str(),
                    r.passed ? "pass" : "FAIL",
                    r.seconds);
      out << line << judged_scores(*c.suite_case, r) << '\n';
      if (!r.passed) out << std::string(width + 2, ' ') << "-> " << r.message << '\n';
    }
  }
  std::snprintf(
      line, sizeof line, "%zu of %zu cases passed in %.2f s\n", passed, results.size(), seconds);
  out << line;
  return out.str();
}

}  // namespace locoid::cli
