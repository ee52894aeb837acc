#include "metrics/own_walk.hpp"

#include <algorithm>
#include <cmath>
#include <exception>
#include <limits>
#include <sstream>
#include <vector>

#include "reference/locomotion/synthesize.hpp"
#include "reference/locomotion/training_feet.hpp"

namespace locoid::metrics {
namespace {

GaitMetrics on_training_floor(const LocomotionModel& model, const Motion& motion) {
  GaitParams params;
  params.floor_m = model.floor_m;
  return gait_metrics(model.skeleton, model.chains, motion, model.meters_per_unit, params);
}

}  // namespace

double median_of_finite(std::vector<double> v) {
  std::erase_if(v, [](double x) { return !std::isfinite(x); });
  if (v.empty()) return std::numeric_limits<double>::quiet_NaN();
  std::sort(v.begin(), v.end());
  const std::size_t h = v.size() / 2;
  return v.size() % 2 == 1 ? v[h] : 0.5 * (v[h - 1] + v[h]);
}

std::array<double, kGaitBounds.size()> gait_figures(const GaitMetrics& g) {
  return {g.cadence_steps_min, g.knee_range_deg, swing_clearance_cm(g)};
}

std::string own_walk_disagreement(const LocomotionModel& model) {
  const double speed = model.mean_speed_m_s;
  std::ostringstream walk;
  walk.precision(3);
  walk << "the model's own walk (a " << kOwnWalkSeconds * speed << " m line at its captures' mean "
       << "speed, " << speed << " m/s)";
  Motion motion;
  try {
    const Path line{{}, {LineSegment{kOwnWalkSeconds * speed}}};
    motion = synthesize_along_path(model, line, {.speed_m_s = speed, .start_pose = nullptr});
  } catch (const std::exception& e) {
    return walk.str() + " was refused: " + e.what();
  }
  const auto walked = gait_figures(on_training_floor(model, motion));
  std::vector<std::vector<double>> per_trial(kGaitBounds.size());
  for (const TrainingTrial& trial : model.trials) {
    const auto f = gait_figures(on_training_floor(model, trial_motion(model, trial)));
    for (std::size_t k = 0; k < f.size(); ++k) per_trial[k].push_back(f[k]);
  }
  std::ostringstream out;
  out.precision(3);
  for (std::size_t k = 0; k < kGaitBounds.size(); ++k) {
    const GaitBound& b = kGaitBounds[k];
    const double captured = median_of_finite(per_trial[k]);
    if (!std::isfinite(captured)) continue;  // the captures have no such figure to hold it to
    const double ratio = walked[k] / captured;
    if (ratio >= b.min && ratio <= b.max) continue;
    out << (out.tellp() > 0 ? "; " : "") << b.what << " ";
    if (std::isfinite(walked[k]))
      out << walked[k] << " " << b.unit << " against the captures' " << captured << " (" << ratio
          << "x, expected " << b.min << "-" << b.max << "x)";
    else
      out << "none (no strides or swings found) against the captures' " << captured << " "
          << b.unit;
  }
  if (out.tellp() == 0) return "";
  return walk.str() + " does not walk like its captures: " + out.str();
}

}  // namespace locoid::metrics
