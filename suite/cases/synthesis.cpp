// The suite's synthesis cases (groups.hpp): learn a locomotion model, walk it along artificial
// paths as `locoid walk` does (reference/locomotion/synthesize.hpp) and judge whether the result
// walks, with the gait metrics of metrics/gait_metrics.hpp (docs/locomotion_data.md defines each).

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>
#include <vector>

#include "metrics/gait_metrics.hpp"
#include "reference/io/bvh.hpp"
#include "reference/locomotion/foot_lock.hpp"
#include "reference/locomotion/learn.hpp"
#include "reference/locomotion/synthesize.hpp"
#include "suite/cases/builders.hpp"
#include "suite/cases/groups.hpp"
#include "suite/results/motion_json.hpp"
#include "suite/results/score_json.hpp"
#include "synthetic/walker.hpp"

namespace locoid::suite {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

/// One walk of a case: a path (or a duration on a line) at a speed.
struct PathWalk {
  std::string label;
  Path path;
  double speed_m_s;       ///< 0: the model's mean training speed
  double duration_s = 0;  ///< > 0: `path` is a line walked for this long at the walk's speed
};

Path line(double length_m) { return {{}, {LineSegment{length_m}}}; }

Path arc(double radius_m, double angle_deg) {
  // 2 m of straight walking before and after, so that the turn is walked in a stride.
  return {{},
          {LineSegment{2.0},
           ArcSegment{radius_m, angle_deg * std::numbers::pi / 180.0},
           LineSegment{2.0}}};
}

/// Two cubic Beziers, a left and then a right bend of about 60 degrees each over 8 m.
Path s_curve() {
  const BezierSegment left{
      {Eigen::Vector2d(1.5, 0), Eigen::Vector2d(2.5, 1.5), Eigen::Vector2d(4, 2)}};
  const BezierSegment right{
      {Eigen::Vector2d(1.5, 0), Eigen::Vector2d(2.5, -1.5), Eigen::Vector2d(4, -2)}};
  return {{}, {left, right}};
}

/// The walks of DESIGN.md 2.7's synthesis check.
std::vector<PathWalk> walks() {
  return {{"line-60s", Path{}, 0, 60},
          {"line-10m-0.8", line(10), 0.8},
          {"line-10m-1.1", line(10), 1.1},
          {"line-10m-1.6", line(10), 1.6},
          {"arc-90-r2", arc(2, 90), 0},
          {"arc-180-r1", arc(1, 180), 0},
          {"s-curve", s_curve(), 0},
          {"short-2m", line(2), 0}};
}

/// Frames whose channel values equal the previous frame's to the last bit.
int frozen_frames(const Motion& motion) {
  int frozen = 0;
  for (int f = 1; f < motion.frames(); ++f)
    frozen += motion.values.row(f) == motion.values.row(f - 1) ? 1 : 0;
  return frozen;
}

/// What the case says about one walk: its scores (prefixed "<label>."), its plots.synthesis
/// record and its BVH.
struct WalkResult {
  metrics::GaitMetrics gait;
  int frozen_frames = 0;
  json record;
  std::string bvh;
};

WalkResult walk_and_measure(const LocomotionModel& model,
                            const PathWalk& w,
                            const std::string& case_name,
                            const json& captures) {
  const double speed = w.speed_m_s > 0 ? w.speed_m_s : model.mean_speed_m_s;
  const Path path = w.duration_s > 0 ? line(w.duration_s * speed) : w.path;
  const Motion motion =
      synthesize_along_path(model, path, {.speed_m_s = w.speed_m_s, .start_pose = nullptr});
  metrics::GaitParams params;
  params.floor_m = model.floor_m;
  WalkResult r;
  r.gait =
      metrics::gait_metrics(model.skeleton, model.chains, motion, model.meters_per_unit, params);
  r.bvh = io::to_bvh_string(model.skeleton, motion);
  const std::string file =
      "synthesis/" + case_name.substr(case_name.find('/') + 1) + "/" + w.label + ".bvh";
  r.record = {
      {"case", case_name},
      {"implementation", "reference"},
      {"label", w.label},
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

/// The cadence and step length of each training capture, as the report plots them.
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

/// The scores of one walk, "<label>.<score>": the worse foot for the stance figures.
void add_scores(const std::string& label,
                const metrics::GaitMetrics& g,
                int frozen,
                std::map<std::string, double>& scores) {
  const auto score = [&](const std::string& name, double value) {
    scores[label + "." + name] = value;
  };
  for (const auto& [name, value] : metrics::gait_summary(g)) score(name, value);
  score("frozen_frames", frozen);
}

/// The bounds (issue-style figures from the captures, docs/locomotion_data.md):
/// - the gait is sustained: the knee range of the last 10 s at least 0.85 of the first 10 s;
/// - planted feet: the stance toe's median speed at most 10 cm/s (captures: 2-4) and each foot
///   still at least 25 % of the frames (captures: 41-46 %);
/// - cadence follows speed: at 1.6 m/s at least 1.15 x the cadence at 0.8 m/s (the walking
///   relation docs/locomotion.md cites gives 1.49);
/// - steps carry the body: step length x cadence within 15 % of the speed on the lines;
/// - clean starts and ends: the largest knee flexion and toe height of the first and last second
///   within the training captures' (Bandai: knee 22-75 deg, toe 12-15 cm; bounds 80 deg, 20 cm);
/// - turns: the pelvis at least 1.5 deg into the 2 m arc, the trunk leaning at least 0.75 deg
///   (captured turns: 3-7 deg and 1.5-2.7 deg);
/// - no foot below the ground: the toe joints at most 1 cm below the training floor (the foot
///   lock keeps them on it; a centimetre is the spread of a capture's stance toe heights);
/// - no frozen frames (a diverging or stuck cascade; NaN is refused by synthesize_along_path).
std::vector<Threshold> synthesis_thresholds(const std::vector<PathWalk>& ws) {
  std::vector<Threshold> t = {at_least("line-60s.knee_trend", 0.85),
                              at_least("cadence_ratio_1.6_over_0.8", 1.15),
                              at_least("arc-90-r2.pelvis_into_turn_deg", 1.5),
                              at_least("arc-90-r2.trunk_lean_deg", 0.75)};
  for (const PathWalk& w : ws) {
    t.push_back(at_most(w.label + ".stance_speed_median_cm_s", 10.0));
    t.push_back(at_least(w.label + ".still_fraction", 0.25));
    t.push_back(at_most(w.label + ".start_knee_max_deg", 80.0));
    t.push_back(at_most(w.label + ".start_toe_height_max_cm", 20.0));
    t.push_back(at_most(w.label + ".end_knee_max_deg", 80.0));
    t.push_back(at_most(w.label + ".end_toe_height_max_cm", 20.0));
    t.push_back(at_most(w.label + ".penetration_cm", 1.0));
    t.push_back(at_most(w.label + ".frozen_frames", 0.0));
    if (w.label.starts_with("line-"))
      t.push_back({.score = w.label + ".step_speed_ratio", .min = 0.85, .max = 1.15});
  }
  return t;
}

CaseOutcome synthesize_case(const std::string& case_name, const std::vector<Capture>& training) {
  const LocomotionModel model = learn_locomotion(training, {});
  const json captures = capture_points(training);
  CaseOutcome outcome;
  outcome.plots["synthesis"] = json::array();
  for (const PathWalk& w : walks()) {
    // A walk the synthesis refuses (diverging) has no scores: its thresholds fail as missing
    // and plots.synthesis_errors says why; the other walks are still judged.
    WalkResult r;
    try {
      r = walk_and_measure(model, w, case_name, captures);
    } catch (const std::runtime_error& e) {
      outcome.plots["synthesis_errors"][w.label] = e.what();
      continue;
    }
    add_scores(w.label, r.gait, r.frozen_frames, outcome.scores);
    outcome.files[r.record["bvh"].get<std::string>()] = std::move(r.bvh);
    outcome.plots["synthesis"].push_back(std::move(r.record));
  }
  // Only when both walks were synthesized (a refused walk has no scores, and the ratio then
  // fails as missing rather than as 0 / x).
  const auto fast = outcome.scores.find("line-10m-1.6.cadence_steps_min");
  const auto slow = outcome.scores.find("line-10m-0.8.cadence_steps_min");
  if (fast != outcome.scores.end() && slow != outcome.scores.end())
    outcome.scores["cadence_ratio_1.6_over_0.8"] = fast->second / slow->second;
  return outcome;
}

SuiteCase synthesis_case(const std::string& name, const std::string& description) {
  SuiteCase c;
  c.name = name;
  c.group = "synthesis";
  c.description = description;
  c.reference_only = true;
  const std::vector<PathWalk> ws = walks();
  c.thresholds = synthesis_thresholds(ws);
  for (const PathWalk& w : ws)
    for (const char* s : {"cadence_steps_min", "step_length_m", "knee_range_deg", "penetration_cm"})
      c.reported.push_back(w.label + "." + s);
  for (const PathWalk& w : ws)
    if (w.label.starts_with("arc") || w.label == "s-curve") {
      c.reported.push_back(w.label + ".pelvis_into_turn_deg");
      c.reported.push_back(w.label + ".trunk_lean_deg");
    }
  return c;
}

}  // namespace

Notes add_synthesis_cases(Battery& battery) {
  SuiteCase procedural = synthesis_case(
      "synthesis/procedural",
      "learn from 8 procedural walks (30 fps), walk 60 s on a line, 10 m at 0.8 / 1.1 / 1.6 m/s, "
      "arcs of 90 deg (r = 2 m) and 180 deg (r = 1 m), an S-curve and 2 m: a sustained gait, "
      "planted feet, cadence that follows speed, clean starts and ends, turns");
  procedural.quick = true;
  procedural.parameters = {{"trials", 8}, {"seed", 11}, {"fps", 30}};
  procedural.run = [name = procedural.name](const Implementation&) {
    std::vector<Capture> trials;
    for (synthetic::WalkerParams p : synthetic::random_walker_params(8, 11)) {
      p.frame_time_s = 1.0 / 30.0;
      synthetic::WalkTrial t = synthetic::make_walk_trial(p);
      trials.push_back({"procedural " + std::to_string(trials.size()), t.skeleton, t.motion});
    }
    return synthesize_case(name, trials);
  };
  battery.cases.push_back(std::move(procedural));

  const std::optional<fs::path>& data = battery.data_dir;
  const fs::path dir = data ? *data / "mocap" / "bandai_namco_dataset2" : fs::path();
  std::vector<fs::path> files;
  if (data && fs::is_directory(dir))
    for (const fs::directory_entry& e : fs::directory_iterator(dir))
      if (e.path().extension() == ".bvh") files.push_back(e.path());
  if (files.empty())
    return {missing_data_note(
        "synthesis/bandai", "the Bandai walks", data, fs::path("mocap") / "bandai_namco_dataset2")};
  std::sort(files.begin(), files.end());
  SuiteCase bandai =
      synthesis_case("synthesis/bandai",
                     "learn from the " + std::to_string(files.size()) +
                         " Bandai walks, walk the paths of synthesis/procedural: the same bounds");
  bandai.parameters = {{"data", dir.string()}, {"captures", files.size()}};
  bandai.run = [name = bandai.name, files](const Implementation&) {
    std::vector<Capture> captures;
    for (const fs::path& f : files) {
      io::BvhFile b = io::read_bvh(f);
      captures.push_back({f.filename().string(), std::move(b.skeleton), std::move(b.motion)});
    }
    return synthesize_case(name, captures);
  };
  battery.cases.push_back(std::move(bandai));
  return {};
}

}  // namespace locoid::suite
