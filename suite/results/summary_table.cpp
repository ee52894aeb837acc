#include "suite/results/summary_table.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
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

/// "score=value" for the judged scores of the case, e.g. "markov_rel_error=3.1e-14", then the
/// reported ones in brackets: the first kSummaryScores of them and how many more results.json
/// has (a synthesis case judges ~60 scores; its missed ones are on the "->" line below it).
std::string judged_scores(const SuiteCase& c, const ImplementationResult& r) {
  std::string text;
  std::size_t shown = 0, more = 0;
  auto append = [&](const std::string& name, bool reported) {
    if (shown == kSummaryScores) {
      ++more;
      return;
    }
    ++shown;
    const auto found = r.outcome.scores.find(name);
    if (!text.empty()) text += "  ";
    text += (reported ? "[" : "") + name + "=" +
            (found == r.outcome.scores.end() ? "n/a" : short_number(found->second)) +
            (reported ? "]" : "");
  };
  for (const Threshold& t : c.thresholds) append(t.score, false);
  for (const std::string& name : c.reported) append(name, true);
  if (more > 0) text += "  (+" + std::to_string(more) + " more in results.json)";
  return text;
}

std::string result_text(const ImplementationResult& r) {
  if (r.passed) return "pass";
  const bool error = r.end != RunEnd::kCompleted;
  if (r.judged) return error ? "ERROR" : "FAIL";
  return error ? "error" : "miss";
}

}  // namespace

std::string summary_table(const std::vector<CaseResult>& results,
                          double seconds,
                          const std::vector<std::string>& judged) {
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
                    result_text(r).c_str(),
                    r.seconds);
      out << line << judged_scores(*c.suite_case, r) << '\n';
      if (!r.passed) out << std::string(width + 2, ' ') << "-> " << r.message << '\n';
    }
  }
  std::string judged_text, comparisons;
  for (const std::string& name : judged) judged_text += (judged_text.empty() ? "" : ", ") + name;
  std::map<std::string, std::size_t> comparison_failed;  // in the order of first appearance
  std::vector<std::string> comparison_names;
  for (const CaseResult& c : results)
    for (const ImplementationResult& r : c.implementations)
      if (!r.judged) {
        if (!comparison_failed.count(r.implementation))
          comparison_names.push_back(r.implementation);
        comparison_failed[r.implementation] += r.passed ? 0 : 1;
      }
  for (const std::string& name : comparison_names)
    comparisons += (comparisons.empty() ? "" : ", ") + name + " failed " +
                   std::to_string(comparison_failed[name]);
  std::snprintf(line,
                sizeof line,
                "%zu of %zu cases passed for %s (judged) in %.2f s",
                passed,
                results.size(),
                judged_text.c_str(),
                seconds);
  out << line;
  if (!comparisons.empty()) out << "; comparisons (not judged): " << comparisons;
  out << '\n';
  return out.str();
}

}  // namespace locoid::suite
