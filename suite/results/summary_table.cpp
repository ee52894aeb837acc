#include "suite/results/summary_table.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>
#include <string>
#include <vector>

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
            (r.outcome.not_comparable.count(name) ? " (not comparable)" : "") +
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

/// `text` left-aligned in `width` columns (never cut: a longer text pushes the row).
std::string pad(const std::string& text, std::size_t width) {
  return text.size() >= width ? text : text + std::string(width - text.size(), ' ');
}

std::string seconds_text(double seconds) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%8.3f", seconds);
  return buffer;
}

std::string join(const std::vector<std::string>& parts, const char* separator) {
  std::string text;
  for (const std::string& part : parts) text += (text.empty() ? "" : separator) + part;
  return text;
}

/// "mine: 0 passed, 0 missed, 0 errored, 3 not run (3 reference-only options ...)".
std::string counts_line(const VerdictCounts& c) {
  std::string text = counts_text(c);
  std::vector<std::string> reasons;
  for (const auto& [reason, cases] : c.not_run_reasons)
    reasons.push_back(std::to_string(cases) + " " + reason.substr(0, reason.find(" (")));
  if (!reasons.empty()) text += " (" + join(reasons, "; ") + ")";
  return text;
}

}  // namespace

std::string summary_table(const std::vector<CaseResult>& results,
                          double seconds,
                          const std::vector<VerdictCounts>& counts) {
  std::size_t width = 4, impl_width = 10;
  for (const CaseResult& r : results) width = std::max(width, r.suite_case->name.size());
  for (const VerdictCounts& c : counts) impl_width = std::max(impl_width, c.implementation.size());
  std::ostringstream out;
  const auto row = [&](const std::string& case_name,
                       const std::string& impl,
                       const std::string& result,
                       const std::string& time,
                       const std::string& scores) {
    out << pad(case_name, width) << "  " << pad(impl, impl_width) << ' ' << pad(result, 7) << ' '
        << pad(time, 8) << "  " << scores << '\n';
  };
  row("case", "impl", "result", " seconds", "judged scores");
  for (const CaseResult& c : results) {
    for (const ImplementationResult& r : c.implementations) {
      row(c.suite_case->name,
          r.implementation,
          result_text(r),
          seconds_text(r.seconds),
          judged_scores(*c.suite_case, r));
      if (!r.passed) out << std::string(width + 2, ' ') << "-> " << r.message << '\n';
    }
    for (const NotRun& n : c.not_run)
      if (n.judged) row(c.suite_case->name, n.implementation, "not run", "", "(" + n.reason + ")");
  }
  std::vector<std::string> judged_names;
  for (const VerdictCounts& c : counts)
    if (c.judged) {
      judged_names.push_back(c.implementation);
      out << "judged      " << counts_line(c) << '\n';
    }
  for (const VerdictCounts& c : counts)
    if (!c.judged) out << "comparison  " << counts_line(c) << '\n';
  std::size_t passed = 0, not_run = 0;
  for (const CaseResult& c : results) {
    passed += c.verdict == Verdict::kPassed ? 1 : 0;
    not_run += c.verdict == Verdict::kNotRun ? 1 : 0;
  }
  char time[32];
  std::snprintf(time, sizeof time, "%.2f s", seconds);
  out << results.size() << (results.size() == 1 ? " case in " : " cases in ") << time << " for "
      << join(judged_names, ", ") << " (judged): " << passed << " passed, "
      << results.size() - passed - not_run << " failed, " << not_run
      << " not run by a judged implementation\n";
  return out.str();
}

}  // namespace locoid::suite
