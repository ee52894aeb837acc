#include "suite/results/baseline.hpp"

#include <gtest/gtest.h>

namespace locoid::suite {
namespace {

nlohmann::json results_with(const nlohmann::json& scores, bool passed = true) {
  return {{"schema", "locoid-suite-results"},
          {"cases",
           {{{"name", "exactness/a"},
             {"implementations",
              {{{"implementation", "reference"}, {"passed", passed}, {"scores", scores}}}}}}}};
}

std::vector<std::string> regressed_scores(const nlohmann::json& before, const nlohmann::json& now) {
  std::vector<std::string> names;
  for (const Regression& r : compare_with_baseline(before, now, "b.json").regressions)
    names.push_back(r.score);
  return names;
}

TEST(MetricKind, FollowsTheScoreName) {
  EXPECT_EQ(metric_kind("multi.markov_rel_error"), MetricKind::kError);
  EXPECT_EQ(metric_kind("max_principal_angle_deg"), MetricKind::kError);
  EXPECT_EQ(metric_kind("markov_rel_diff_to_reference"), MetricKind::kError);
  EXPECT_EQ(metric_kind("markov_ratio_noise_floor_to_largest_gap"), MetricKind::kError);
  EXPECT_EQ(metric_kind("ls.fit_percent_min"), MetricKind::kFit);
  EXPECT_EQ(metric_kind("fit_gain_over_published"), MetricKind::kFit);
  EXPECT_EQ(metric_kind("stage_seconds"), MetricKind::kTime);
  EXPECT_EQ(metric_kind("markov_slope"), MetricKind::kOther);
  EXPECT_EQ(metric_kind("noise-floor.order"), MetricKind::kOther);
  // "ratio" as a word of the name, not inside one: a penetration is no error ratio.
  EXPECT_EQ(metric_kind("model_footskate_ratio"), MetricKind::kError);
  EXPECT_EQ(metric_kind("arc.penetration_cm"), MetricKind::kOther);
}

TEST(CompareWithBaseline, ErrorsHaveARelativeFactorAndAnAbsoluteFloor) {
  const nlohmann::json before =
      results_with({{"markov_rel_error", 1e-15}, {"hinf_rel_error", 0.1}});
  // 3e-15 against 1e-15 is rounding, not a regression (the floor); 0.14 against 0.1 is within 1.5x.
  EXPECT_TRUE(regressed_scores(
                  before, results_with({{"markov_rel_error", 3e-15}, {"hinf_rel_error", 0.14}}))
                  .empty());
  EXPECT_EQ(regressed_scores(before,
                             results_with({{"markov_rel_error", 1e-6}, {"hinf_rel_error", 0.16}})),
            (std::vector<std::string>{"hinf_rel_error", "markov_rel_error"}));
}

TEST(CompareWithBaseline, FitsLosePointsOtherScoresMustStayAndTimesAreIgnored) {
  const nlohmann::json before =
      results_with({{"fit_percent_mean", 90.0}, {"markov_slope", -0.5}, {"total_seconds", 1.0}});
  EXPECT_TRUE(regressed_scores(before,
                               results_with({{"fit_percent_mean", 89.5},
                                             {"markov_slope", -0.52},
                                             {"total_seconds", 100.0}}))
                  .empty());
  EXPECT_EQ(regressed_scores(
                before,
                results_with(
                    {{"fit_percent_mean", 88.0}, {"markov_slope", -0.3}, {"total_seconds", 1.0}})),
            (std::vector<std::string>{"fit_percent_mean", "markov_slope"}));
}

TEST(CompareWithBaseline, MissingScoresAndNewFailuresRegressNewCasesAreNotes) {
  const nlohmann::json before = results_with({{"markov_rel_error", 1e-15}});
  nlohmann::json now = results_with({{"markov_rel_error", nullptr}}, false);
  now["cases"].push_back({{"name", "new/case"}, {"implementations", nlohmann::json::array()}});
  const BaselineComparison c = compare_with_baseline(before, now, "b.json");
  ASSERT_EQ(c.regressions.size(), 2u);
  EXPECT_EQ(c.regressions[0].score, "passed");
  EXPECT_EQ(c.regressions[1].score, "markov_rel_error");
  ASSERT_EQ(c.notes.size(), 1u);
  EXPECT_NE(c.notes[0].find("new/case"), std::string::npos);
  // A case that failed in the baseline and still fails is no regression.
  EXPECT_TRUE(regressed_scores(results_with({}, false), results_with({}, false)).empty());
}

TEST(CompareWithBaseline, AJudgedFailureTheBaselineDoesNotHoldIsARegression) {
  // A new --impl (or a new case) that fails has no known failure to excuse it: a regression if
  // it is judged; a failing comparison or a passing result is a note only.
  const nlohmann::json before = results_with({{"markov_rel_error", 1e-15}});
  nlohmann::json now = results_with({{"markov_rel_error", 1e-15}});
  const auto implementation = [](const char* name, bool passed, bool judged) {
    return nlohmann::json{{"implementation", name},
                          {"passed", passed},
                          {"judged", judged},
                          {"scores", nlohmann::json::object()}};
  };
  now["cases"][0]["implementations"].push_back(implementation("mine", false, true));
  now["cases"][0]["implementations"].push_back(implementation("peer", false, false));
  now["cases"][0]["implementations"].push_back(implementation("good", true, true));
  now["cases"].push_back(
      {{"name", "new/case"}, {"implementations", {implementation("mine", false, true)}}});
  const BaselineComparison c = compare_with_baseline(before, now, "b.json");
  ASSERT_EQ(c.regressions.size(), 2u);
  EXPECT_EQ(c.regressions[0].case_name, "exactness/a");
  EXPECT_EQ(c.regressions[0].implementation, "mine");
  EXPECT_EQ(c.regressions[0].score, "passed");
  EXPECT_EQ(c.regressions[1].case_name, "new/case");
  EXPECT_EQ(c.notes.size(), 4u);  // three implementations and one case not in the baseline
}

TEST(CompareWithBaseline, AJudgedScoreRegressesOnlyTowardsItsBound) {
  // Scores without a direction in their name take it from the case's thresholds: under an
  // at_most bound a drop is an improvement, under an at_least bound a rise is; with both bounds
  // (or none) a change either way is flagged.
  const auto judged = [](const nlohmann::json& scores) {
    nlohmann::json r = results_with(scores);
    r["cases"][0]["thresholds"] = {{{"score", "stance_cm_s"}, {"max", 10.0}, {"min", nullptr}},
                                   {{"score", "still_fraction"}, {"max", nullptr}, {"min", 0.25}},
                                   {{"score", "step_speed"}, {"max", 1.15}, {"min", 0.85}}};
    return r;
  };
  const nlohmann::json before =
      judged({{"stance_cm_s", 40.0}, {"still_fraction", 0.2}, {"step_speed", 1.0}, {"other", 1.0}});
  EXPECT_TRUE(regressed_scores(before,
                               judged({{"stance_cm_s", 8.0},
                                       {"still_fraction", 0.5},
                                       {"step_speed", 1.05},
                                       {"other", 1.05}}))
                  .empty());
  EXPECT_EQ(regressed_scores(before,
                             judged({{"stance_cm_s", 50.0},
                                     {"still_fraction", 0.1},
                                     {"step_speed", 0.8},
                                     {"other", 0.8}})),
            (std::vector<std::string>{"other", "stance_cm_s", "step_speed", "still_fraction"}));
}

TEST(CompareWithBaseline, AJudgedScoreMayMoveATenthOfTheWayToItsBoundOrAFifthOfTheBound) {
  // Near zero the relative rule alone flags noise: a planted foot's 0.6 cm/s becoming 1.0, or 2
  // becoming 3.5, is no regression against a bound of 10 (within a fifth of it, kBoundFloor), 0.6
  // becoming 2.7 is; an error ratio of 0.1 under a max of 0.5 may reach 0.15 by the factor and
  // 0.14 by the margin (no floor for errors: they have their factor); a cadence in [90, 130] at
  // 110 may fall by a fifth of 40 (8) or the relative 11, not to 97.
  const auto judged = [](const nlohmann::json& scores) {
    nlohmann::json r = results_with(scores);
    r["cases"][0]["thresholds"] = {{{"score", "stance_cm_s"}, {"max", 10.0}, {"min", nullptr}},
                                   {{"score", "near_cm_s"}, {"max", 10.0}, {"min", nullptr}},
                                   {{"score", "lean_deg_min"}, {"max", nullptr}, {"min", 0.75}},
                                   {{"score", "footskate_ratio"}, {"max", 0.5}, {"min", nullptr}},
                                   {{"score", "cadence"}, {"max", 130.0}, {"min", 90.0}}};
    return r;
  };
  const nlohmann::json before = judged({{"stance_cm_s", 0.6},
                                        {"near_cm_s", 2.0},
                                        {"lean_deg_min", 2.75},
                                        {"footskate_ratio", 0.1},
                                        {"cadence", 110.0},
                                        {"unjudged_cm", 3e-14}});
  EXPECT_TRUE(regressed_scores(before,
                               judged({{"stance_cm_s", 1.0},
                                       {"near_cm_s", 3.5},
                                       {"lean_deg_min", 2.56},
                                       {"footskate_ratio", 0.149},
                                       {"cadence", 99.5},
                                       {"unjudged_cm", 3.2e-14}}))
                  .empty());
  EXPECT_EQ(regressed_scores(before,
                             judged({{"stance_cm_s", 2.7},
                                     {"near_cm_s", 4.1},
                                     {"lean_deg_min", 2.45},
                                     {"footskate_ratio", 0.16},
                                     {"cadence", 97.0},
                                     {"unjudged_cm", 4e-5}})),
            (std::vector<std::string>{"cadence",
                                      "footskate_ratio",
                                      "lean_deg_min",
                                      "near_cm_s",
                                      "stance_cm_s",
                                      "unjudged_cm"}));
}

TEST(CompareWithBaseline, AFlippedContactDecisionNearZeroIsNoRegression) {
  // Issue 26: with OPENBLAS_NUM_THREADS=2 instead of 1, one foot-contact decision flipped and
  // synthesis/procedural's stance speed went from 0.74 to 1.93 cm/s (bound 10); the case passed.
  nlohmann::json before = results_with({{"line.stance_toe_cm_s", 0.74}});
  before["cases"][0]["thresholds"] = {
      {{"score", "line.stance_toe_cm_s"}, {"max", 10.0}, {"min", nullptr}}};
  nlohmann::json flipped = before, worse = before, past = before;
  flipped["cases"][0]["implementations"][0]["scores"]["line.stance_toe_cm_s"] = 1.93;
  worse["cases"][0]["implementations"][0]["scores"]["line.stance_toe_cm_s"] = 2.9;
  past["cases"][0]["implementations"][0]["scores"]["line.stance_toe_cm_s"] = 9.99;
  EXPECT_TRUE(regressed_scores(before, flipped).empty());
  EXPECT_EQ(regressed_scores(before, worse), std::vector<std::string>{"line.stance_toe_cm_s"});
  EXPECT_EQ(regressed_scores(before, past), std::vector<std::string>{"line.stance_toe_cm_s"});
  // Near the bound the floor allows any move that stays within it: 9.5 -> 9.99 (the case still
  // passes), while crossing the bound is a regression by the case's verdict.
  nlohmann::json near = before, nearer = before;
  near["cases"][0]["implementations"][0]["scores"]["line.stance_toe_cm_s"] = 9.5;
  nearer["cases"][0]["implementations"][0]["scores"]["line.stance_toe_cm_s"] = 9.99;
  EXPECT_TRUE(regressed_scores(near, nearer).empty());
}

}  // namespace
}  // namespace locoid::suite
