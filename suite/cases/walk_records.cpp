#include "suite/cases/walk_records.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

#include "reference/io/bvh.hpp"
#include "reference/locomotion/synthesize.hpp"
#include "suite/results/motion_json.hpp"
#include "suite/results/score_json.hpp"

namespace locoid::suite {
namespace {

using nlohmann::json;

/// Frames whose channel values equal the previous frame's to the last bit.
int frozen_frames(const Motion& motion) {
  int frozen = 0;
  for (int f = 1; f < motion.frames(); ++f)
    frozen += motion.values.row(f) == motion.values.row(f - 1) ? 1 : 0;
  return frozen;
}

}  // namespace

Path line_path(double length_m) { return {{}, {LineSegment{length_m}}}; }

Path arc_path(double radius_m, double angle_deg) {
  return {{},
          {LineSegment{2.0},
           ArcSegment{radius_m, angle_deg * std::numbers::pi / 180.0},
           LineSegment{2.0}}};
}

Path s_curve_path() {
  const BezierSegment left{
      {Eigen::Vector2d(1.5, 0), Eigen::Vector2d(2.5, 1.5), Eigen::Vector2d(4, 2)}};
  const BezierSegment right{
      {Eigen::Vector2d(1.5, 0), Eigen::Vector2d(2.5, -1.5), Eigen::Vector2d(4, -2)}};
  return {{}, {left, right}};
}

WalkResult measure_motion(const LocomotionModel& model,
                          const std::string& label,
                          double speed,
                          const Motion& motion,
                          const std::string& case_name,
                          const json& captures) {
  metrics::GaitParams params;
  params.floor_m = model.floor_m;
  WalkResult r;
  r.gait =
      metrics::gait_metrics(model.skeleton, model.chains, motion, model.meters_per_unit, params);
  r.bvh = io::to_bvh_string(model.skeleton, motion);
  const std::string file = case_name + "/" + label + ".bvh";
  r.record = {
      {"case", case_name},
      {"implementation", "reference"},
      {"label", label},
      {"speed_m_s", speed},
      {"frame_time_s", motion.frame_time_s},
      {"bvh", file},
      {"skeleton", skeleton_json(model.skeleton)},
      {"filmstrip", filmstrip_json(model.skeleton, motion, model.meters_per_unit, params.floor_m)},
      {"feet",
       {{"left", foot_series_json(r.gait.left_series)},
        {"right", foot_series_json(r.gait.right_series)}}},
      {"knee_flexion_deg",
       {{"left", numbers_json(r.gait.left_series.knee_deg)},
        {"right", numbers_json(r.gait.right_series.knee_deg)}}},
      {"gait",
       {{"cadence_steps_min", number_or_null(r.gait.cadence_steps_min)},
        {"step_length_m", number_or_null(r.gait.step_length_m)}}},
      {"captures", captures}};
  r.frozen_frames = frozen_frames(motion);
  return r;
}

WalkResult walk_and_measure(const LocomotionModel& model,
                            const PathWalk& w,
                            const std::string& case_name,
                            const json& captures) {
  const double speed = w.speed_m_s > 0 ? w.speed_m_s : model.mean_speed_m_s;
  const Path path = w.duration_s > 0 ? line_path(w.duration_s * speed) : w.path;
  const Motion motion =
      synthesize_along_path(model, path, {.speed_m_s = w.speed_m_s, .start_pose = nullptr});
  return measure_motion(model, w.label, speed, motion, case_name, captures);
}

json capture_points(const std::vector<Capture>& captures) {
  json points = json::array();
  for (const Capture& c : captures) {
    const ChainAssignment chains = assign_chains(c.skeleton, &c.motion);
    const double mpu = estimate_units(c.skeleton, c.motion, chains).meters_per_unit;
    const metrics::GaitMetrics g = metrics::gait_metrics(c.skeleton, chains, c.motion, mpu);
    points.push_back({{"name", c.name},
                      {"speed_m_s", g.speed_m_s},
                      {"cadence_steps_min", number_or_null(g.cadence_steps_min)},
                      {"step_length_m", number_or_null(g.step_length_m)}});
  }
  return points;
}

metrics::GaitMetrics capture_gait(const LocomotionModel& model, const Capture& c) {
  metrics::GaitParams params;
  params.floor_m = model.floor_m;
  return metrics::gait_metrics(c.skeleton, model.chains, c.motion, model.meters_per_unit, params);
}

CapturedRange captured_range(const LocomotionModel& model, const std::vector<Capture>& captures) {
  CapturedRange r;
  for (const Capture& c : captures) {
    const metrics::GaitMetrics g = capture_gait(model, c);
    for (const metrics::EdgePose& e : {g.start, g.middle, g.end}) {
      r.knee_max_deg = std::max(r.knee_max_deg, e.knee_max_deg);
      r.toe_height_max_cm = std::max(r.toe_height_max_cm, e.toe_height_max_cm);
    }
  }
  return r;
}

void add_edge_scores(const std::string& label,
                     const metrics::GaitMetrics& g,
                     const CapturedRange& range,
                     std::map<std::string, double>& scores) {
  const double knee = std::max(range.knee_max_deg, g.middle.knee_max_deg);
  const double toe = std::max(range.toe_height_max_cm, g.middle.toe_height_max_cm);
  scores[label + ".start_knee_vs_range"] = g.start.knee_max_deg / knee;
  scores[label + ".start_toe_vs_range"] = g.start.toe_height_max_cm / toe;
  scores[label + ".end_knee_vs_range"] = g.end.knee_max_deg / knee;
  scores[label + ".end_toe_vs_range"] = g.end.toe_height_max_cm / toe;
}

std::optional<metrics::GaitMetrics> record_walk(const LocomotionModel& model,
                                                const PathWalk& w,
                                                const std::string& case_name,
                                                const json& captures,
                                                CaseOutcome& outcome) {
  WalkResult r;
  try {
    r = walk_and_measure(model, w, case_name, captures);
  } catch (const std::runtime_error& e) {
    outcome.plots["synthesis_errors"][w.label] = e.what();
    return std::nullopt;
  }
  add_walk_scores(w.label, r, outcome.scores);
  outcome.files[r.record["bvh"].get<std::string>()] = std::move(r.bvh);
  outcome.plots["synthesis"].push_back(std::move(r.record));
  return std::move(r.gait);
}

void add_cadence_ratio(const std::string& fast,
                       const std::string& slow,
                       const std::string& ratio,
                       std::map<std::string, double>& scores) {
  const auto f = scores.find(fast + ".cadence_steps_min");
  const auto s = scores.find(slow + ".cadence_steps_min");
  if (f != scores.end() && s != scores.end()) scores[ratio] = f->second / s->second;
}

void add_walk_scores(const std::string& label,
                     const WalkResult& r,
                     std::map<std::string, double>& scores) {
  for (const auto& [name, value] : metrics::gait_summary(r.gait))
    scores[label + "." + name] = value;
  scores[label + ".frozen_frames"] = r.frozen_frames;
}

}  // namespace locoid::suite
