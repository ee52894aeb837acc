#include "suite/results/summary_table.hpp"

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "suite/cases/builders.hpp"

namespace locoid::suite {
namespace {

// Appended piecewise: GCC 12 at -O3 warns (-Wrestrict, a false positive, GCC PR 105329) on
// "literal" + std::string, which inserts the literal in front of the temporary.
std::string score_name(std::size_t k) {
  std::string name = "s";
  name += std::to_string(k);
  return name;
}

CaseResult result_of(const SuiteCase& c, std::size_t scores) {
  ImplementationResult r;
  r.implementation = "reference";
  r.passed = true;
  r.verdict = Verdict::kPassed;
  for (std::size_t k = 0; k < scores; ++k) r.outcome.scores[score_name(k)] = static_cast<double>(k);
  CaseResult out;
  out.suite_case = &c;
  out.implementations = {r};
  out.passed = true;
  out.verdict = Verdict::kPassed;
  return out;
}

TEST(SummaryTable, ARowShowsAFewScoresAndCountsTheRest) {
  SuiteCase few, many;
  few.name = "a/few";
  many.name = "a/many";
  for (std::size_t k = 0; k < 3; ++k) few.thresholds.push_back(at_most(score_name(k), 10));
  for (std::size_t k = 0; k < 40; ++k) many.thresholds.push_back(at_most(score_name(k), 100));
  many.reported = {"s40", "s41"};
  const std::vector<CaseResult> results = {result_of(few, 3), result_of(many, 42)};
  const std::vector<std::string> names = {"reference"};
  const std::string text = summary_table(results, 1.0, count_verdicts(results, names, names));
  EXPECT_NE(text.find("s0=0  s1=1  s2=2\n"), std::string::npos) << text;
  const std::string last_shown = score_name(kSummaryScores - 1) + "=";
  EXPECT_NE(text.find(last_shown), std::string::npos) << text;
  EXPECT_EQ(text.find(score_name(kSummaryScores) + "="), std::string::npos) << text;
  std::string more = "(+";
  more += std::to_string(42 - kSummaryScores);
  more += " more in results.json)";
  EXPECT_NE(text.find(more), std::string::npos) << text;
}

// Issue 26: with six --impl names the last line was cut at 255 characters, losing names and the
// time. Every judged implementation is named with its four counts, whole; a judged one that did
// not run a case has a "not run" row with the reason.
TEST(SummaryTable, NamesEveryJudgedImplementationWithItsCountsWhole) {
  SuiteCase c;
  c.name = "a/case";
  c.thresholds = {at_most("s0", 10)};
  CaseResult result = result_of(c, 1);
  std::vector<std::string> names = {"reference"};
  for (int k = 0; k < 6; ++k) {
    std::string name = "a_rather_long_implementation_name_";
    name += std::to_string(k);
    names.push_back(name);
    result.not_run.push_back({name, true, "reference-only options (the case uses options)"});
  }
  result.verdict = Verdict::kNotRun;
  result.passed = false;
  result.implementations[0].judged = false;
  const std::vector<std::string> judged(names.begin() + 1, names.end());
  const std::vector<CaseResult> results = {result};
  const std::string text = summary_table(results, 12.5, count_verdicts(results, names, judged));
  for (const std::string& name : judged) {
    EXPECT_NE(text.find("judged      " + name +
                        ": 0 passed, 0 missed, 0 errored, 1 not run (1 reference-only options)"),
              std::string::npos)
        << text;
    EXPECT_NE(text.find(name + " not run"), std::string::npos) << text;
  }
  EXPECT_NE(text.find("comparison  reference: 1 passed, 0 missed, 0 errored, 0 not run"),
            std::string::npos)
      << text;
  std::string last = "1 case in 12.50 s for ";
  for (std::size_t k = 0; k < judged.size(); ++k) last += (k ? ", " : "") + judged[k];
  last += " (judged): 0 passed, 0 failed, 1 not run by a judged implementation\n";
  EXPECT_NE(text.find(last), std::string::npos) << text;
}

TEST(SummaryTable, MarksAScoreThatIsNotComparable) {
  SuiteCase c;
  c.name = "daisy/x";
  c.thresholds = {at_most("sval_rel_diff_to_published", 1e-6)};
  CaseResult result = result_of(c, 0);
  result.implementations[0].outcome.scores["sval_rel_diff_to_published"] = 55.9;
  result.implementations[0].outcome.not_comparable["sval_rel_diff_to_published"] = "other matrix";
  const std::vector<CaseResult> results = {result};
  const std::vector<std::string> names = {"reference"};
  const std::string text = summary_table(results, 1.0, count_verdicts(results, names, names));
  EXPECT_NE(text.find("sval_rel_diff_to_published=55.9 (not comparable)"), std::string::npos)
      << text;
}

}  // namespace
}  // namespace locoid::suite
