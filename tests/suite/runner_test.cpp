#include "suite/runner.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <limits>
#include <set>
#include <stdexcept>
#include <string>

#include "suite/cases/battery.hpp"
#include "suite/implementations/builtin.hpp"
#include "suite/results/results_json.hpp"
#include "suite/results/verdict_counts.hpp"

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

// Without a data folder the real-data groups add nothing; each says so in one note that names
// its cases and how to get the data (printed by suite::run), and no group prints anything itself.
TEST(BuiltinBattery, LeavesRealDataCasesOutWithANote) {
  testing::internal::CaptureStderr();
  const Battery battery = builtin_battery(std::nullopt);
  EXPECT_EQ(testing::internal::GetCapturedStderr(), "");
  for (const SuiteCase& c : battery.cases) {
    EXPECT_NE(c.group, "daisy") << c.name;
    EXPECT_NE(c.name, "locomotion/bandai");
    EXPECT_NE(c.name, "synthesis/bandai");
    EXPECT_FALSE(c.group == "generality" && c.name.find("procedural") == std::string::npos)
        << c.name;
  }
  ASSERT_EQ(battery.notes.size(), 4u);
  EXPECT_EQ(
      battery.notes[0].rfind("daisy/cd-player-arm, daisy/powerplant and daisy/cd-player-arm-bd "
                             "skipped: no data folder was found for the DaISy records",
                             0),
      0u)
      << battery.notes[0];
  EXPECT_EQ(battery.notes[1].rfind("locomotion/bandai skipped: no data folder", 0), 0u)
      << battery.notes[1];
  EXPECT_EQ(battery.notes[2].rfind("synthesis/bandai skipped: no data folder", 0), 0u)
      << battery.notes[2];
  EXPECT_EQ(battery.notes[3].rfind("generality/bandai-normal, generality/active, ", 0), 0u)
      << battery.notes[3];
  for (const std::string& note : battery.notes) {
    EXPECT_EQ(note.find('\n'), std::string::npos) << note;
    EXPECT_NE(note.find("scripts/fetch_data.sh"), std::string::npos) << note;
  }
}

// A data folder without the files: the note says where they were looked for.
TEST(BuiltinBattery, SaysWhereTheMissingDataWasLookedFor) {
  const std::filesystem::path empty =
      std::filesystem::temp_directory_path() / "locoid_runner_test_no_data";
  const Battery battery = builtin_battery(empty);
  ASSERT_EQ(battery.notes.size(), 4u);
  EXPECT_NE(battery.notes[1].find("the Bandai walks are not in " +
                                  (empty / "mocap" / "bandai_namco_dataset2").string()),
            std::string::npos)
      << battery.notes[1];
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
  broken.identify = [](std::span<const Experiment>, const IdentifyOptions&) -> Identification {
    throw std::invalid_argument("no data");
  };
  const SuiteCase* selected[] = {&c};
  const Implementation implementations[] = {broken};
  std::size_t calls = 0;
  const std::vector<CaseResult> results =
      run_suite(selected,
                implementations,
                [&](std::size_t done, std::size_t total, const std::string& running) {
                  // Before the one run, then once at the end.
                  EXPECT_EQ(running, calls == 0 ? "fake/throws on broken" : "");
                  EXPECT_EQ(done, calls == 0 ? 0u : 1u);
                  EXPECT_EQ(total, 1u);
                  ++calls;
                });
  ASSERT_EQ(results.size(), 1u);
  EXPECT_EQ(calls, 2u);
  EXPECT_FALSE(results[0].passed);
  ASSERT_EQ(results[0].implementations.size(), 1u);
  EXPECT_EQ(results[0].implementations[0].end, RunEnd::kFailed);
  EXPECT_NE(results[0].implementations[0].message.find("the run failed: no data"),
            std::string::npos);

  const nlohmann::json j = results_json(results, {.impl_timeout_seconds = 60});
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
    return builtin_identification(r);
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

  const nlohmann::json j = results_json(results, {.impl_timeout_seconds = 60});
  EXPECT_EQ(j["cases"][1]["applies_to"], nlohmann::json::array({"reference"}));
  const nlohmann::json& run = j["cases"][0]["implementations"][0]["runs"][0];
  EXPECT_EQ(run["poles_true"].size(), 4u);
  EXPECT_EQ(run["poles_estimated"].size(), 4u);
  EXPECT_EQ(run["poles_true"][0].size(), 2u);  // [re, im]
  EXPECT_EQ(run["status"], "success");         // the reference's to_string(IdentifyStatus)
  EXPECT_EQ(run["status_source"], "implementation");
  EXPECT_EQ(run["seconds_source"], "implementation");
  EXPECT_EQ(run["end"], "completed");
}

/// The reference, except that the concatenated run of multi-dataset/vs-concatenation (its only
/// one-experiment dataset) ends as `end` says, and every model says `status`.
Implementation reference_except_concatenated(const std::string& name, bool timed_out) {
  Implementation i = reference_implementation();
  i.name = name;
  i.identify = [timed_out](std::span<const Experiment> experiments, const IdentifyOptions& o) {
    if (experiments.size() == 1)
      throw RunError(timed_out ? "cmd timed out after 2 s (killed)" : "cmd exited with status 4",
                     timed_out,
                     "",
                     "");
    Identification out = builtin_identification(identify(experiments, o));
    out.status = "ill-conditioned";
    out.status_source = "model_file";
    out.message = "peer: cond 3.2e13";
    out.seconds = 0.125;
    out.seconds_source = "model_file";
    out.wall_seconds = 1.5;
    return out;
  };
  return i;
}

// A run that times out fails that run only: the case's finished runs stay, scored, and the
// error names the case, the run and what the implementation said (the limit).
TEST(RunSuite, ATimedOutRunFailsThatRunOnlyAndKeepsTheFinishedOnes) {
  const std::vector<SuiteCase> cases = builtin_battery().cases;
  const std::vector<const SuiteCase*> selected =
      select_cases(cases, false, "multi-dataset/vs-concatenation");
  const Implementation implementations[] = {reference_except_concatenated("slow", true)};
  const std::vector<CaseResult> results = run_suite(selected, implementations, {});
  const ImplementationResult& r = results.at(0).implementations.at(0);
  EXPECT_EQ(r.end, RunEnd::kTimedOut);
  EXPECT_FALSE(r.passed);
  ASSERT_EQ(r.outcome.runs.size(), 2u);
  EXPECT_EQ(r.outcome.runs[0].end, RunEnd::kCompleted);
  EXPECT_LT(r.outcome.scores.at("multi.markov_rel_error"), 1e-9);  // the finished run, scored
  EXPECT_EQ(r.outcome.runs[1].end, RunEnd::kTimedOut);
  EXPECT_EQ(r.outcome.runs[1].status, "timed_out");
  EXPECT_TRUE(std::isnan(r.outcome.scores.at("concatenated.markov_rel_error")));
  ASSERT_EQ(r.errors.size(), 1u);
  EXPECT_EQ(r.errors[0],
            "run 'concatenated' of multi-dataset/vs-concatenation timed out: cmd timed out after "
            "2 s (killed)");
  // The run's own status and message are kept; the identification time is the model file's,
  // the wall time beside it.
  const nlohmann::json j = results_json(results, {.impl_timeout_seconds = 2});
  const nlohmann::json& impl = j["cases"][0]["implementations"][0];
  EXPECT_EQ(impl["end"], "timed_out");
  EXPECT_EQ(impl["errors"].size(), 1u);
  const nlohmann::json& multi = impl["runs"][0];
  EXPECT_EQ(multi["status"], "ill-conditioned");
  EXPECT_EQ(multi["status_source"], "model_file");
  EXPECT_EQ(multi["message"], "peer: cond 3.2e13");
  EXPECT_EQ(multi["seconds"], 0.125);
  EXPECT_EQ(multi["seconds_source"], "model_file");
  EXPECT_EQ(multi["wall_seconds"], 1.5);
  EXPECT_EQ(impl["runs"][1]["end"], "timed_out");
  EXPECT_TRUE(impl["runs"][1]["scores"].is_null());
}

// Only the judged implementations decide a case's verdict; a comparison's failure is reported
// (its own passed, the case's all_passed, summary.comparison_failures) but does not fail it.
TEST(RunSuite, AComparisonsFailureDoesNotFailTheCase) {
  const std::vector<SuiteCase> cases = builtin_battery().cases;
  const std::vector<const SuiteCase*> selected =
      select_cases(cases, false, "multi-dataset/vs-concatenation");
  const Implementation implementations[] = {reference_implementation(),
                                            reference_except_concatenated("weak", false)};
  const std::vector<std::string> judged = {"reference"};
  const std::vector<CaseResult> results = run_suite(selected, implementations, {}, judged);
  const CaseResult& c = results.at(0);
  EXPECT_TRUE(c.passed);
  EXPECT_FALSE(c.all_passed);
  EXPECT_TRUE(c.implementations.at(0).judged);
  EXPECT_FALSE(c.implementations.at(1).judged);
  EXPECT_EQ(c.implementations.at(1).end, RunEnd::kFailed);
  EXPECT_FALSE(c.implementations.at(1).passed);
  const nlohmann::json j = results_json(results, {.judged = judged});
  EXPECT_EQ(j["summary"]["failed"], 0);
  EXPECT_EQ(j["summary"]["judged"], nlohmann::json::array({"reference"}));
  EXPECT_EQ(j["summary"]["comparison_failures"]["weak"],
            nlohmann::json::array({"multi-dataset/vs-concatenation"}));
  EXPECT_EQ(j["cases"][0]["all_passed"], false);

  // Judged, the same weak implementation fails the case.
  const std::vector<std::string> weak = {"weak"};
  EXPECT_FALSE(run_suite(selected, implementations, {}, weak).at(0).passed);
}

// The four verdicts: passed, missed, errored, and not run, which is never a pass. A case no judged
// implementation ran passes for nobody (issue 26: `--impl mine` over 'order-selection/*' said "3
// of 3 cases passed for mine"), and the counts say so for each implementation.
TEST(RunSuite, ACaseNoJudgedImplementationRanIsNotRunNotPassed) {
  SuiteCase shared, reference_only;
  shared.name = "fake/shared";
  reference_only.name = "fake/reference-only";
  reference_only.reference_only = true;
  for (SuiteCase* c : {&shared, &reference_only}) {
    c->thresholds = {{"x", std::nullopt, 1.0}};
    c->run = [](const Implementation& i) {
      if (i.name == "erring") throw std::runtime_error("no model");
      CaseOutcome out;
      out.scores["x"] = i.name == "missing" ? 2.0 : 0.5;
      return out;
    };
  }
  std::vector<Implementation> impls;
  for (const char* name : {"reference", "mine", "missing", "erring"}) {
    Implementation i;
    i.name = name;
    impls.push_back(i);
  }
  const SuiteCase* selected[] = {&shared, &reference_only};
  const std::vector<std::string> judged = {"mine"};
  const std::vector<CaseResult> results = run_suite(selected, impls, {}, judged);
  ASSERT_EQ(results.size(), 2u);
  EXPECT_EQ(results[0].verdict, Verdict::kPassed);
  ASSERT_EQ(results[0].implementations.size(), 4u);
  EXPECT_EQ(results[0].implementations[1].verdict, Verdict::kPassed);
  EXPECT_EQ(results[0].implementations[2].verdict, Verdict::kMissed);
  EXPECT_EQ(results[0].implementations[3].verdict, Verdict::kErrored);
  const CaseResult& idle = results[1];
  EXPECT_EQ(idle.verdict, Verdict::kNotRun);
  EXPECT_FALSE(idle.passed);
  ASSERT_EQ(idle.not_run.size(), 3u);
  EXPECT_EQ(idle.not_run[0].implementation, "mine");
  EXPECT_TRUE(idle.not_run[0].judged);
  EXPECT_EQ(idle.not_run[0].reason.rfind("reference-only options", 0), 0u)
      << idle.not_run[0].reason;
  EXPECT_FALSE(idle.not_run[1].judged);

  // Judging "missing" or "erring" gives the case their verdict.
  const std::vector<std::string> missing = {"missing"}, erring = {"mine", "erring"};
  EXPECT_EQ(run_suite(selected, impls, {}, missing).at(0).verdict, Verdict::kMissed);
  EXPECT_EQ(run_suite(selected, impls, {}, erring).at(0).verdict, Verdict::kErrored);

  const std::vector<std::string> names = {"reference", "mine", "missing", "erring"};
  const std::vector<VerdictCounts> counts = count_verdicts(results, names, judged);
  ASSERT_EQ(counts.size(), 4u);
  EXPECT_EQ(counts_text(counts[1]), "mine: 1 passed, 0 missed, 0 errored, 1 not run");
  EXPECT_EQ(counts_text(counts[0]), "reference: 2 passed, 0 missed, 0 errored, 0 not run");
  EXPECT_EQ(counts_text(counts[3]), "erring: 0 passed, 0 missed, 1 errored, 1 not run");
  EXPECT_TRUE(judged_that_ran_nothing(counts).empty());

  const nlohmann::json j = results_json(results, {.implementations = impls, .judged = judged});
  EXPECT_EQ(j["summary"]["passed"], 1);
  EXPECT_EQ(j["summary"]["failed"], 0);
  EXPECT_EQ(j["summary"]["not_run"], 1);
  EXPECT_EQ(j["cases"][1]["verdict"], "not_run");
  EXPECT_EQ(j["cases"][1]["passed"], false);
  EXPECT_EQ(j["cases"][1]["not_run"][0]["implementation"], "mine");
  EXPECT_EQ(j["cases"][0]["implementations"][2]["verdict"], "missed");
  EXPECT_EQ(j["summary"]["implementations"][1]["name"], "mine");
  EXPECT_EQ(j["summary"]["implementations"][1]["not_run"], 1);

  // A judged implementation that ran nothing is named, with why.
  const SuiteCase* only_reference[] = {&reference_only};
  const std::vector<CaseResult> none = run_suite(only_reference, impls, {}, judged);
  const std::vector<std::string> idle_lines =
      judged_that_ran_nothing(count_verdicts(none, names, judged));
  ASSERT_EQ(idle_lines.size(), 1u);
  EXPECT_EQ(idle_lines[0].rfind("mine ran none of the 1 cases (1 reference-only options", 0), 0u)
      << idle_lines[0];
}

// A score that measures another quantity for an implementation is shown, not judged.
TEST(RunSuite, ANotComparableScoreIsNotJudged) {
  SuiteCase c;
  c.name = "fake/sval";
  c.thresholds = {{"sval_rel_diff", std::nullopt, 1e-6}, {"fit", 50.0, std::nullopt}};
  c.run = [](const Implementation& i) {
    CaseOutcome out;
    out.scores = {{"sval_rel_diff", 55.9}, {"fit", i.name == "poor" ? 10.0 : 80.0}};
    out.not_comparable["sval_rel_diff"] = "singular values of another matrix";
    return out;
  };
  std::vector<Implementation> impls(2);
  impls[0].name = "era";
  impls[1].name = "poor";
  const SuiteCase* selected[] = {&c};
  const std::vector<CaseResult> results = run_suite(selected, impls, {});
  EXPECT_EQ(results[0].implementations[0].verdict, Verdict::kPassed);
  EXPECT_EQ(results[0].implementations[1].verdict, Verdict::kMissed);  // the fit still counts
  ASSERT_EQ(results[0].implementations[1].failures.size(), 1u);
  EXPECT_EQ(results[0].implementations[1].failures[0].rfind("fit = 10", 0), 0u);
  const nlohmann::json j = results_json(results, {.implementations = impls});
  EXPECT_EQ(j["cases"][0]["implementations"][0]["not_comparable"]["sval_rel_diff"],
            "singular values of another matrix");
  EXPECT_EQ(j["cases"][0]["implementations"][0]["scores"]["sval_rel_diff"], 55.9);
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
