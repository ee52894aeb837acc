#include "suite/results/verdict_counts.hpp"

#include <algorithm>

namespace locoid::suite {

std::vector<VerdictCounts> count_verdicts(const std::vector<CaseResult>& results,
                                          std::span<const std::string> names,
                                          std::span<const std::string> judged) {
  std::vector<VerdictCounts> out;
  for (const std::string& name : names) {
    VerdictCounts counts;
    counts.implementation = name;
    counts.judged = judged.empty() || std::find(judged.begin(), judged.end(), name) != judged.end();
    for (const CaseResult& c : results) {
      for (const ImplementationResult& r : c.implementations) {
        if (r.implementation != name) continue;
        counts.passed += r.verdict == Verdict::kPassed ? 1 : 0;
        counts.missed += r.verdict == Verdict::kMissed ? 1 : 0;
        counts.errored += r.verdict == Verdict::kErrored ? 1 : 0;
      }
      for (const NotRun& n : c.not_run)
        if (n.implementation == name) {
          ++counts.not_run;
          ++counts.not_run_reasons[n.reason];
        }
    }
    out.push_back(std::move(counts));
  }
  return out;
}

std::string counts_text(const VerdictCounts& c) {
  return c.implementation + ": " + std::to_string(c.passed) + " passed, " +
         std::to_string(c.missed) + " missed, " + std::to_string(c.errored) + " errored, " +
         std::to_string(c.not_run) + " not run";
}

std::vector<std::string> judged_that_ran_nothing(std::span<const VerdictCounts> counts) {
  std::vector<std::string> lines;
  for (const VerdictCounts& c : counts) {
    if (!c.judged || c.ran() > 0) continue;
    std::string reasons;
    for (const auto& [reason, cases] : c.not_run_reasons)
      reasons += (reasons.empty() ? "" : "; ") + std::to_string(cases) + " " +
                 reason.substr(0, reason.find(" ("));
    lines.push_back(c.implementation + " ran none of the " + std::to_string(c.not_run) +
                    " cases (" + (reasons.empty() ? "no case selected" : reasons) + ")");
  }
  return lines;
}

}  // namespace locoid::suite
