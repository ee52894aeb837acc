/// @file
/// `locoid suite --baseline FILE`: every score of every case and implementation against a stored
/// results.json, with a tolerance per kind of metric (docs/suite.md, "Baselines").
#pragma once

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace locoid::suite {

/// How a score is compared, chosen from its name (the part after the last '.').
enum class MetricKind {
  kError,  ///< *error*, *angle_deg, *rel_diff*, *_ratio / ratio_*, d_max_abs: lower is better
  kFit,    ///< *fit_percent*, *vaf_percent*, fit_gain*: higher is better, in points
  kTime,   ///< *seconds*: never compared
  kOther,  ///< everything else (order, spectral radius, slopes): must stay put
};
MetricKind metric_kind(const std::string& score);

/// The tolerances (docs/suite.md explains the choice).
inline constexpr double kErrorFactor = 1.5;     ///< error regresses above 1.5 x baseline + floor
inline constexpr double kErrorFloor = 1e-9;     ///< so that 1e-15 against 3e-15 is not a regression
inline constexpr double kFitPoints = 1.0;       ///< fit regresses below baseline - 1 point
inline constexpr double kOtherRelative = 0.1;   ///< other scores: |change| <= 10 % |baseline|
inline constexpr double kOtherAbsolute = 1e-9;  ///< ... + 1e-9
/// A score judged by a bound may also move towards it by 10 % of the baseline's distance to it:
/// 0.6 -> 1.0 cm/s of a stance-speed bound of 10 is no regression (a relative rule alone flags
/// the noise of scores near zero), 2 -> 3.5 is.
inline constexpr double kBoundShare = 0.1;
/// ... and, for the scores of no error or fit kind (gait figures, ratios, slopes), by at least a
/// fifth of the bound's size (|bound|, or max - min with both), up to the bound itself: such
/// scores often follow a yes/no decision (a foot contact), which last-bit changes can flip. With
/// two BLAS threads instead of one, one flipped contact moved synthesis/procedural's stance speed
/// from 0.74 to 1.93 cm/s under its bound of 10, and the case still passes; 0.74 -> 2.9 regresses.
/// Near a bound the share alone would allow nothing; crossing it fails the case, which regresses.
inline constexpr double kBoundFloor = 0.2;

/// One score (or pass/fail) that got worse.
struct Regression {
  std::string case_name, implementation, score;
  nlohmann::json baseline, current;  ///< numbers, null (NaN, missing) or booleans (passed)
  std::string rule;                  ///< the tolerance it broke, in words
};

struct BaselineComparison {
  std::string file;
  std::size_t compared = 0;  ///< scores compared
  std::vector<Regression> regressions;
  std::vector<std::string> notes;  ///< cases or implementations in only one of the two runs

  nlohmann::json to_json() const;
  std::string regression_line(const Regression& r) const;
};

/// Reads a results.json written by `locoid suite` (any schema version: only cases[].name,
/// implementations[].implementation, passed and scores are used). Throws io::FileError-style
/// std::runtime_error naming the file and the field that is missing or malformed.
nlohmann::json read_baseline(const std::filesystem::path& file);

/// `results` (a results_json) without what a comparison never reads (the per-run records and the
/// plots): what `--save-baseline` writes and reports/baseline/ holds (~10x smaller).
nlohmann::json baseline_json(nlohmann::json results);

/// Compares the cases of `current` (a results_json) that the baseline also has.
BaselineComparison compare_with_baseline(const nlohmann::json& baseline,
                                         const nlohmann::json& current,
                                         const std::string& file);

}  // namespace locoid::suite
