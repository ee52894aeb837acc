#include "suite/results/baseline.hpp"

#include <cmath>
#include <cstdio>
#include <fstream>
#include <limits>
#include <map>
#include <stdexcept>

namespace locoid::suite {
namespace {

bool contains(const std::string& text, const char* part) {
  return text.find(part) != std::string::npos;
}

std::string number_text(const nlohmann::json& value) {
  if (!value.is_number()) return value.dump();
  char text[32];
  std::snprintf(text, sizeof text, "%.6g", value.get<double>());
  return text;
}

/// A score's bounds in the case's thresholds (results.json's cases[].thresholds); infinite where
/// it has none.
struct Bounds {
  double min = -std::numeric_limits<double>::infinity();
  double max = std::numeric_limits<double>::infinity();
};

Bounds bounds_of(const nlohmann::json& thresholds, const std::string& score) {
  Bounds bounds;
  if (!thresholds.is_array()) return bounds;
  for (const nlohmann::json& t : thresholds) {
    if (t.value("score", "") != score) continue;
    if (t.contains("max") && t["max"].is_number()) bounds.max = t["max"].get<double>();
    if (t.contains("min") && t["min"].is_number()) bounds.min = t["min"].get<double>();
  }
  return bounds;
}

/// How far a score may move towards a bound before it counts as a regression: kBoundShare of
/// the baseline's distance to it (`margin`, positive while the baseline is within the bound), or
/// at least `floor` but never past the bound; 0 without a bound (an infinite margin) or for a
/// baseline already past it.
double margin_tolerance(double margin, double floor = 0) {
  if (!(margin > 0 && std::isfinite(margin))) return 0.0;
  return std::min(margin, std::max(kBoundShare * margin, floor));
}

/// kBoundFloor of the size of the bound `bound` (the interval's width when `other` is finite too).
double bound_floor(double bound, double other) {
  return kBoundFloor * (std::isfinite(other) ? std::abs(bound - other) : std::abs(bound));
}

/// The margin rule in words: "<lead> more than 10 % of the way to <which> bound".
std::string towards_bound(const char* lead, const char* which) {
  char text[96];
  std::snprintf(text,
                sizeof text,
                "%s more than %g %% of the way to %s bound",
                lead,
                100 * kBoundShare,
                which);
  return text;
}

/// The broken rule, or "" when `current` is within tolerance of `baseline`.
std::string check_score(const std::string& score,
                        const nlohmann::json& baseline,
                        const nlohmann::json& current,
                        const Bounds& bounds) {
  const MetricKind kind = metric_kind(score);
  if (kind == MetricKind::kTime || !baseline.is_number()) return "";  // nothing to keep
  if (!current.is_number()) return "was a number, now missing or not finite";
  const double b = baseline.get<double>(), c = current.get<double>();
  const double up = margin_tolerance(bounds.max - b);
  char rule[256];
  switch (kind) {
    case MetricKind::kError: {
      if (c <= std::max(kErrorFactor * b + kErrorFloor, b + up)) return "";
      const std::string margin = up > 0 ? towards_bound(" and", "its max") : std::string();
      std::snprintf(rule,
                    sizeof rule,
                    "error above %g x baseline + %g%s",
                    kErrorFactor,
                    kErrorFloor,
                    margin.c_str());
      return rule;
    }
    case MetricKind::kFit:
      if (c >= b - kFitPoints) return "";
      std::snprintf(rule, sizeof rule, "fit more than %g point below the baseline", kFitPoints);
      return rule;
    case MetricKind::kOther: {
      // A change towards the better side of a score judged by one bound only is an improvement;
      // a change towards a bound may use kBoundShare of the way there.
      const double relative = kOtherRelative * std::abs(b) + kOtherAbsolute;
      const double up_floor = margin_tolerance(bounds.max - b, bound_floor(bounds.max, bounds.min));
      const double down_floor =
          margin_tolerance(b - bounds.min, bound_floor(bounds.min, bounds.max));
      const bool only_max = std::isfinite(bounds.max) && !std::isfinite(bounds.min);
      const bool only_min = std::isfinite(bounds.min) && !std::isfinite(bounds.max);
      const bool rose = c > b + std::max(relative, up_floor),
                 fell = c < b - std::max(relative, down_floor);
      if (!(only_max ? rose : only_min ? fell : rose || fell)) return "";
      const std::string floor =
          ", and by more than " + std::to_string(int(100 * kBoundFloor)) + " % of the bound's size";
      const std::string direction =
          only_max   ? " upwards" + towards_bound(", and by", "its max") + floor
          : only_min ? " downwards" + towards_bound(", and by", "its min") + floor
          : std::isfinite(bounds.max) || std::isfinite(bounds.min)
              ? towards_bound(", and by", "a") + floor
              : std::string();
      std::snprintf(rule,
                    sizeof rule,
                    "changed by more than %g %% (+%g)%s",
                    100 * kOtherRelative,
                    kOtherAbsolute,
                    direction.c_str());
      return rule;
    }
    case MetricKind::kTime:
      break;
  }
  return "";
}

/// case name -> implementation name -> implementation result.
using Index = std::map<std::string, std::map<std::string, const nlohmann::json*>>;

Index index_results(const nlohmann::json& results) {
  Index index;
  for (const nlohmann::json& c : results.at("cases")) {
    auto& implementations = index[c.at("name").get<std::string>()];
    for (const nlohmann::json& i : c.at("implementations"))
      implementations[i.at("implementation").get<std::string>()] = &i;
  }
  return index;
}

}  // namespace

MetricKind metric_kind(const std::string& score) {
  const std::size_t dot = score.rfind('.');
  const std::string name = dot == std::string::npos ? score : score.substr(dot + 1);
  if (contains(name, "seconds")) return MetricKind::kTime;
  if (contains(name, "fit_percent") || contains(name, "vaf_percent") ||
      name.rfind("fit_gain", 0) == 0)
    return MetricKind::kFit;
  if (contains(name, "error") || contains(name, "angle_deg") || contains(name, "rel_diff") ||
      contains(name, "_ratio") || contains(name, "ratio_") || name == "d_max_abs")
    return MetricKind::kError;
  return MetricKind::kOther;
}

nlohmann::json read_baseline(const std::filesystem::path& file) {
  std::ifstream in(file);
  if (!in)
    throw std::runtime_error(file.string() +
                             ": cannot open the baseline (hint: a results.json written by "
                             "`locoid suite`, e.g. reports/baseline/quick.json)");
  nlohmann::json baseline;
  try {
    baseline = nlohmann::json::parse(in);
  } catch (const nlohmann::json::exception& e) {
    throw std::runtime_error(file.string() + ": not valid JSON: " + e.what());
  }
  if (!baseline.is_object() || baseline.value("schema", "") != "locoid-suite-results")
    throw std::runtime_error(file.string() +
                             ": expected \"schema\": \"locoid-suite-results\" (a results.json of "
                             "`locoid suite`), found " +
                             (baseline.is_object() && baseline.contains("schema")
                                  ? baseline["schema"].dump()
                                  : std::string("no schema")));
  try {
    for (const nlohmann::json& c : baseline.at("cases")) {
      c.at("name").get<std::string>();
      for (const nlohmann::json& i : c.at("implementations")) {
        i.at("implementation").get<std::string>();
        i.at("passed").get<bool>();
        if (!i.at("scores").is_object()) throw std::runtime_error("scores is not an object");
      }
    }
  } catch (const std::exception& e) {
    throw std::runtime_error(file.string() +
                             ": malformed cases[]: expected name and implementations[] with "
                             "implementation, passed and scores: " +
                             e.what());
  }
  return baseline;
}

nlohmann::json baseline_json(nlohmann::json results) {
  for (nlohmann::json& c : results["cases"])
    for (nlohmann::json& i : c["implementations"]) {
      i.erase("runs");
      i.erase("plots");
    }
  results["baseline"] = nullptr;  // the comparison of this run is not part of the next one
  return results;
}

BaselineComparison compare_with_baseline(const nlohmann::json& baseline,
                                         const nlohmann::json& current,
                                         const std::string& file) {
  BaselineComparison out;
  out.file = file;
  const Index before = index_results(baseline), now = index_results(current);
  std::map<std::string, nlohmann::json> thresholds;  // the current run's, by case
  for (const nlohmann::json& c : current.at("cases"))
    thresholds[c.at("name").get<std::string>()] = c.value("thresholds", nlohmann::json());
  // A result the baseline does not hold is a note; if it is judged and fails, it is also a
  // regression: there is no known failure to excuse it (a new --impl that errors must not pass a
  // run with --baseline).
  const auto judged_failure = [&out](const std::string& case_name,
                                     const std::string& implementation,
                                     const nlohmann::json& result) {
    if (result.value("judged", true) && !result.at("passed").get<bool>())
      out.regressions.push_back({case_name,
                                 implementation,
                                 "passed",
                                 nullptr,
                                 false,
                                 "not in the baseline, and fails (judged)"});
  };
  for (const auto& [case_name, implementations] : now) {
    const auto old_case = before.find(case_name);
    if (old_case == before.end()) {
      out.notes.push_back(case_name + ": not in the baseline (new case)");
      for (const auto& [implementation, result] : implementations)
        judged_failure(case_name, implementation, *result);
      continue;
    }
    const nlohmann::json& case_thresholds = thresholds[case_name];
    for (const auto& [implementation, result] : implementations) {
      const auto old = old_case->second.find(implementation);
      if (old == old_case->second.end()) {
        out.notes.push_back(case_name + " / " + implementation + ": not in the baseline");
        judged_failure(case_name, implementation, *result);
        continue;
      }
      const nlohmann::json& b = *old->second;
      if (b.at("passed").get<bool>() && !result->at("passed").get<bool>())
        out.regressions.push_back({case_name,
                                   implementation,
                                   "passed",
                                   true,
                                   false,
                                   "passed in the baseline, fails now"});
      const nlohmann::json& scores = result->at("scores");
      for (const auto& [score, value] : b.at("scores").items()) {
        const nlohmann::json current_value = scores.contains(score) ? scores[score] : nullptr;
        ++out.compared;
        const std::string rule =
            check_score(score, value, current_value, bounds_of(case_thresholds, score));
        if (!rule.empty())
          out.regressions.push_back({case_name, implementation, score, value, current_value, rule});
      }
    }
  }
  for (const auto& [case_name, implementations] : before)
    if (!now.count(case_name)) out.notes.push_back(case_name + ": in the baseline, not run");
  return out;
}

std::string BaselineComparison::regression_line(const Regression& r) const {
  return r.case_name + " / " + r.implementation + ": " + r.score + " " + number_text(r.baseline) +
         " -> " + number_text(r.current) + " (" + r.rule + ")";
}

nlohmann::json BaselineComparison::to_json() const {
  nlohmann::json regressions_json = nlohmann::json::array();
  for (const Regression& r : regressions)
    regressions_json.push_back({{"case", r.case_name},
                                {"implementation", r.implementation},
                                {"score", r.score},
                                {"baseline", r.baseline},
                                {"current", r.current},
                                {"rule", r.rule}});
  return {{"file", file},
          {"compared", compared},
          {"regressions", regressions_json},
          {"notes", notes},
          {"tolerances",
           {{"error_factor", kErrorFactor},
            {"error_floor", kErrorFloor},
            {"fit_points", kFitPoints},
            {"other_relative", kOtherRelative},
            {"other_absolute", kOtherAbsolute},
            {"bound_share", kBoundShare},
            {"bound_floor", kBoundFloor}}}};
}

}  // namespace locoid::suite
