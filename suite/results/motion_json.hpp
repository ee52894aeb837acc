/// @file
/// JSON spelling of a motion for the report's pictures, shared by the suite's synthesis cases
/// (plots.synthesis, docs/results_schema.md) and `locoid view` (app/view.hpp): the skeleton, a
/// filmstrip of world positions, and per-frame series (NaN as null).
#pragma once

#include <nlohmann/json.hpp>
#include <vector>

#include "metrics/gait_metrics.hpp"
#include "reference/skeleton/skeleton.hpp"

namespace locoid::suite {

/// Seconds between a filmstrip's samples (docs/results_schema.md, plots.synthesis).
inline constexpr double kFilmstripIntervalS = 0.3;

/// A per-frame series, NaN as null.
nlohmann::json numbers_json(const std::vector<double>& values);

/// {"toe_height_m", "speed_m_s", "stance"} of one foot.
nlohmann::json foot_series_json(const metrics::FootSeries& series);

/// {"joint_names", "parents"} (-1 for a root).
nlohmann::json skeleton_json(const Skeleton& skeleton);

/// {"interval_s", "frames"}: world positions (metres, Y up, the floor `floor_m` at y = 0) of
/// every joint every kFilmstripIntervalS seconds, from t = 0 to the last frame (the nearest
/// frame to each time).
nlohmann::json filmstrip_json(const Skeleton& skeleton,
                              const Motion& motion,
                              double meters_per_unit,
                              double floor_m);

}  // namespace locoid::suite
