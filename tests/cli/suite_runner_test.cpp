#include "cli/suite_runner.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <set>
#include <stdexcept>

#include "cli/results_json.hpp"
#include "cli/suite_cases.hpp"

namespace locoid::cli {
namespace {

TEST(CheckThresholds, JudgesBoundsMissingAndNanScores) {
  const std::vector<Threshold> thresholds = {{"a", std::nullopt, 1.0},
                                             {"b", 0.5, std::nullopt},
                                             {"c", -1.0, 1.0},
                                             {"missing", std::nullopt, 1.0},
                                             {"nan", std::nullopt, 1.0}};
  const std::map<std::string, double> scores = {
      {"a", 1.0}, {"b", 0.4}, {"c", 0.0}, {"nan", std::numeric_limits<double>::quiet_NaN()}};
  const std::vector<std::string> failures = check_thresholds(thresholds, scores);
  ASSERT_EQ(failures.size(), 3u);
  EXPECT_NE(failures[0].find("b = 0.4 < 0.5"), std::string::npos) << failures[0];
  EXPECT_NE(failures[1].find("missing"), std::string::npos) << failures[1];
  EXPECT_NE(failures[2].find("NaN"), std::string::npos) << failures[2];
}

TEST(BuiltinCases, HaveUniqueNamesThresholdsAndAQuickSubset) {
  const std::vector<SuiteCase> cases = builtin_cases();
  std::set<std::string> names;
  std::size_t quick = 0;
  for (const SuiteCase& c : cases) {
    EXPECT_TRUE(names.insert(c.name).second) << "duplicate " << c.name;
    EXPECT_FALSE(c.thresholds.empty()) << c.name;
    EXPECT_EQ(c.name.rfind(c.group + "/", 0), 0u) << c.name << " is not in group " << c.group;
    EXPECT_TRUE(static_cast<bool>(c.run)) << c.name;
    quick += c.quick ? 1 : 0;
  }
  EXPECT_GT(quick, 0u);
  EXPECT_LT(quick, cases.size());
}

TEST(SelectCases, FiltersByQuickAndGlob) {
  const std::vector<SuiteCase> cases = builtin_cases();
  for (const SuiteCase* c : select_cases(cases, false, "exactness/*"))
    EXPECT_EQ(c->group, "exactness");
  for (const SuiteCase* c : select_cases(cases, true, "")) EXPECT_TRUE(c->quick);
  EXPECT_EQ(select_cases(cases, false, "").size(), cases.size());
  EXPECT_THROW(select_cases(cases, false, "no-such-case"), std::invalid_argument);
}

TEST(RunSuite, RecordsAThrowingImplementationAsAFailedCase) {
  SuiteCase c;
  c.name = "fake/throws";
  c.group = "fake";
  c.thresholds = {{"x", std::nullopt, 1.0}};
  c.run = [](const Implementation& implementation) {
    implementation.identify({}, {});
    return CaseOutcome{};
  };
  const Implementation broken{"broken", [](std::span<const Experiment>, const IdentifyOptions&) {
                                throw std::invalid_argument("no data");
                                return IdentifyResult{};
                              }};
  const SuiteCase* selected[] = {&c};
  const Implementation implementations[] = {broken};
  std::size_t calls = 0;
  const std::vector<CaseResult> results =
      run_suite(selected, implementations, [&](std::size_t, std::size_t, const SuiteCase&, double) {
        ++calls;
      });
  ASSERT_EQ(results.size(), 1u);
  EXPECT_EQ(calls, 1u);
  EXPECT_FALSE(results[0].passed);
  ASSERT_EQ(results[0].implementations.size(), 1u);
  EXPECT_NE(results[0].implementations[0].message.find("no data"), std::string::npos);

  const nlohmann::json j = results_json(results, {false, "", 0.0});
  EXPECT_EQ(j["schema_version"], kResultsSchemaVersion);
  EXPECT_EQ(j["summary"]["failed"], 1);
  EXPECT_EQ(j["cases"][0]["implementations"][0]["implementation"], "broken");
  EXPECT_TRUE(j["machine"].contains("hostname"));
}

}  // namespace
}  // namespace locoid::cli
