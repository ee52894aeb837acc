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
  for (std::size_t k = 0; k < scores; ++k) r.outcome.scores[score_name(k)] = static_cast<double>(k);
  CaseResult out;
  out.suite_case = &c;
  out.implementations = {r};
  out.passed = true;
  return out;
}

TEST(SummaryTable, ARowShowsAFewScoresAndCountsTheRest) {
  SuiteCase few, many;
  few.name = "a/few";
  many.name = "a/many";
  for (std::size_t k = 0; k < 3; ++k) few.thresholds.push_back(at_most(score_name(k), 10));
  for (std::size_t k = 0; k < 40; ++k) many.thresholds.push_back(at_most(score_name(k), 100));
  many.reported = {"s40", "s41"};
  const std::string text =
      summary_table({result_of(few, 3), result_of(many, 42)}, 1.0, {"reference"});
  EXPECT_NE(text.find("s0=0  s1=1  s2=2\n"), std::string::npos) << text;
  const std::string last_shown = score_name(kSummaryScores - 1) + "=";
  EXPECT_NE(text.find(last_shown), std::string::npos) << text;
  EXPECT_EQ(text.find(score_name(kSummaryScores) + "="), std::string::npos) << text;
  std::string more = "(+";
  more += std::to_string(42 - kSummaryScores);
  more += " more in results.json)";
  EXPECT_NE(text.find(more), std::string::npos) << text;
}

}  // namespace
}  // namespace locoid::suite
