#include "suite/runner.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <set>
#include <stdexcept>

#include "suite/cases/battery.hpp"
#include "suite/implementations/builtin.hpp"
#include "suite/results/results_json.hpp"

namespace locoid::suite {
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

TEST(BuiltinBattery, HasUniqueNamesThresholdsAndAQuickSubset) {
  const std::vector<SuiteCase> cases = builtin_battery().cases;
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

// Without a data folder the real-data groups add nothing; the locomotion group says so in a note
// (printed by suite::run), and no group prints anything itself.
TEST(BuiltinBattery, LeavesRealDataCasesOutWithANote) {
  testing::internal::CaptureStderr();
  const Battery battery = builtin_battery(std::nullopt);
  EXPECT_EQ(testing::internal::GetCapturedStderr(), "");
  for (const SuiteCase& c : battery.cases) {
    EXPECT_NE(c.group, "daisy") << c.name;
    EXPECT_NE(c.name, "locomotion/bandai");
  }
  ASSERT_EQ(battery.notes.size(), 1u);
  EXPECT_EQ(battery.notes[0].rfind("locomotion/bandai left out", 0), 0u) << battery.notes[0];
}

TEST(SelectCases, FiltersByQuickAndGlob) {
  const std::vector<SuiteCase> cases = builtin_battery().cases;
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
  Implementation broken;
  broken.name = "broken";
  broken.identify = [](std::span<const Experiment>, const IdentifyOptions&) -> IdentifyResult {
    throw std::invalid_argument("no data");
  };
  const SuiteCase* selected[] = {&c};
  const Implementation implementations[] = {broken};
  std::size_t calls = 0;
  const std::vector<CaseResult> results = run_suite(
      selected,
      implementations,
      [&](std::size_t, std::size_t, const SuiteCase&, const std::string&, double) { ++calls; });
  ASSERT_EQ(results.size(), 1u);
  EXPECT_EQ(calls, 1u);
  EXPECT_FALSE(results[0].passed);
  ASSERT_EQ(results[0].implementations.size(), 1u);
  EXPECT_EQ(results[0].implementations[0].end, RunEnd::kFailed);
  EXPECT_NE(results[0].implementations[0].message.find("the run failed: no data"),
            std::string::npos);

  const nlohmann::json j = results_json(results, {false, "", 0.0, {}, "", 60, nullptr});
  EXPECT_EQ(j["schema_version"], kResultsSchemaVersion);
  EXPECT_EQ(j["summary"]["failed"], 1);
  EXPECT_EQ(j["cases"][0]["implementations"][0]["implementation"], "broken");
  EXPECT_TRUE(j["machine"].contains("hostname"));
}

TEST(IsInternalError, IsALogicErrorThatIsNotBadInput) {
  EXPECT_TRUE(is_internal_error(std::logic_error("bug")));
  EXPECT_TRUE(is_internal_error(std::out_of_range("index")));
  EXPECT_FALSE(is_internal_error(std::invalid_argument("bad input")));
  EXPECT_FALSE(is_internal_error(std::runtime_error("bad file")));
}

// Our own bug (std::logic_error) inside an implementation's run is not the data's fault: the
// run ends as an internal error and says so.
TEST(RunSuite, RecordsALogicErrorAsAnInternalError) {
  SuiteCase c;
  c.name = "fake/bug";
  c.group = "fake";
  c.thresholds = {{"x", std::nullopt, 1.0}};
  c.run = [](const Implementation&) -> CaseOutcome {
    throw std::logic_error("r_factor: unresolved strategy (bug in locoid)");
  };
  Implementation any;
  any.name = "any";
  const SuiteCase* selected[] = {&c};
  const Implementation implementations[] = {any};
  const std::vector<CaseResult> results = run_suite(selected, implementations, {});
  ASSERT_EQ(results.size(), 1u);
  ASSERT_EQ(results[0].implementations.size(), 1u);
  const ImplementationResult& r = results[0].implementations[0];
  EXPECT_EQ(r.end, RunEnd::kInternalError);
  EXPECT_FALSE(r.passed);
  EXPECT_EQ(r.message,
            "internal error: r_factor: unresolved strategy (bug in locoid) (please report)");
}

// A reference-only case runs on the reference alone, and results.json says so; a noise-free
// case compares every other implementation's model with the reference's.
TEST(RunSuite, SkipsReferenceOnlyCasesAndScoresAgreementWithTheReference) {
  const std::vector<SuiteCase> cases = builtin_battery().cases;
  const std::vector<const SuiteCase*> exact = select_cases(cases, false, "exactness/n4-m2-p3");
  const std::vector<const SuiteCase*> eq11 = select_cases(cases, false, "bd-method/exact");
  ASSERT_EQ(exact.size(), 1u);
  ASSERT_EQ(eq11.size(), 1u);
  EXPECT_FALSE(exact[0]->reference_only);
  EXPECT_TRUE(eq11[0]->reference_only);

  // A second "implementation" that perturbs the reference's D by 1e-3: it must be caught.
  Implementation off = reference_implementation();
  off.name = "off";
  off.identify = [](std::span<const Experiment> experiments, const IdentifyOptions& options) {
    IdentifyResult r = identify(experiments, options);
    r.model.D.array() += 1e-3;
    return r;
  };
  const Implementation implementations[] = {reference_implementation(), off};
  const SuiteCase* selected[] = {exact[0], eq11[0]};
  const std::vector<CaseResult> results = run_suite(selected, implementations, {});
  ASSERT_EQ(results.size(), 2u);
  ASSERT_EQ(results[0].implementations.size(), 2u);
  EXPECT_EQ(results[0].implementations[0].outcome.scores.at("markov_rel_diff_to_reference"), 0);
  EXPECT_GT(results[0].implementations[1].outcome.scores.at("markov_rel_diff_to_reference"), 1e-6);
  EXPECT_TRUE(results[0].implementations[0].passed);
  EXPECT_FALSE(results[0].implementations[1].passed);
  EXPECT_EQ(results[1].applies_to, std::vector<std::string>{"reference"});
  ASSERT_EQ(results[1].implementations.size(), 1u);

  const nlohmann::json j = results_json(results, {false, "", 0.0, {}, "", 60, nullptr});
  EXPECT_EQ(j["cases"][1]["applies_to"], nlohmann::json::array({"reference"}));
  const nlohmann::json& run = j["cases"][0]["implementations"][0]["runs"][0];
  EXPECT_EQ(run["poles_true"].size(), 4u);
  EXPECT_EQ(run["poles_estimated"].size(), 4u);
  EXPECT_EQ(run["poles_true"][0].size(), 2u);  // [re, im]
  EXPECT_EQ(run["status"], "success");         // RunRecord::status, an IdentifyStatus, by to_string
}

TEST(TrimLog, KeepsBothEndsAndSaysHowMuchWasCut) {
  EXPECT_EQ(trim_log("  short \n"), "short");
  const std::string long_text =
      std::string(100, 'a') + std::string(1000, 'b') + std::string(100, 'c');
  const std::string trimmed = trim_log(long_text, 200);
  EXPECT_EQ(trimmed.substr(0, 100), std::string(100, 'a'));
  EXPECT_EQ(trimmed.substr(trimmed.size() - 100), std::string(100, 'c'));
  EXPECT_NE(trimmed.find("1000 bytes cut"), std::string::npos) << trimmed;
}

}  // namespace
}  // namespace locoid::suite
