#include "suite/results/summary_table.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>

namespace locoid::suite {
namespace {

/// Short but readable: 3.1e-14, 0.062, 99.98, 13.
std::string short_number(double value) {
  char buffer[32];
  const double magnitude = std::abs(value);
  const bool plain = value == 0 || (magnitude >= 1e-2 && magnitude < 1e5);
  std::snprintf(buffer, sizeof buffer, plain ? "%.4g" : "%.2g", value);
  return buffer;
}

/// "score=value" for every judged score of the case, e.g. "markov_rel_error=3.1e-14", then the
/// reported ones in brackets.
std::string judged_scores(const SuiteCase& c, const ImplementationResult& r) {
  std::string text;
  auto append = [&](const std::string& name, bool reported) {
    const auto found = r.outcome.scores.find(name);
    if (!text.empty()) text += "  ";
    text += (reported ? "[" : "") + name + "=" +
            (found == r.outcome.scores.end() ? "n/a" : short_number(found->second)) +
            (reported ? "]" : "");
  };
  for (const Threshold& t : c.thresholds) append(t.score, false);
  for (const std::string& name : c.reported) append(name, true);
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

}  // namespace locoid::suite
