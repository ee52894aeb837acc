// The suite's synthesis cases (groups.hpp): learn a locomotion model, walk it along artificial
// paths as `locoid walk` does (reference/locomotion/synthesize.hpp) and judge whether the result
// walks, with the gait metrics of metrics/gait_metrics.hpp (docs/locomotion_data.md defines each).

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

#include "reference/io/bvh.hpp"
#include "reference/locomotion/learn.hpp"
#include "suite/cases/builders.hpp"
#include "suite/cases/groups.hpp"
#include "suite/cases/walk_records.hpp"
#include "synthetic/walker.hpp"

namespace locoid::suite {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

/// The walks of DESIGN.md 2.7's synthesis check.
std::vector<PathWalk> walks() {
  return {{"line-60s", Path{}, 0, 60},
          {"line-10m-0.8", line_path(10), 0.8},
          {"line-10m-1.1", line_path(10), 1.1},
          {"line-10m-1.6", line_path(10), 1.6},
          {"arc-90-r2", arc_path(2, 90), 0},
          {"arc-180-r1", arc_path(1, 180), 0},
          {"s-curve", s_curve_path(), 0},
          {"short-2m", line_path(2), 0}};
}

/// The bounds (issue-style figures from the captures, docs/locomotion_data.md):
/// - the gait is sustained: the knee range of the last 10 s at least 0.85 of the first 10 s;
/// - planted feet: the stance toe's median speed at most 10 cm/s (captures: 2-4) and each foot
///   still at least 25 % of the frames (captures: 41-46 %);
/// - cadence follows speed: at 1.6 m/s at least 1.15 x the cadence at 0.8 m/s (the walking
///   relation docs/locomotion.md cites gives 1.49);
/// - steps carry the body: step length x cadence within 15 % of the speed on the lines;
/// - clean starts and ends: the largest knee flexion and toe height of the first and last second
///   within kEdgeTolerance of the training captures' range or of the walk's own middle
///   (add_edge_scores; was 80 deg and 20 cm, Bandai's 75 deg and 15 cm with a margin, which a
///   procedural walk at 1.6 m/s, swing toe 20 cm all along, failed at its end);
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
    for (const char* edge : {"start_knee", "start_toe", "end_knee", "end_toe"})
      t.push_back(at_most(w.label + "." + edge + "_vs_range", kEdgeTolerance));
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
  const CapturedRange range = captured_range(model, training);
  CaseOutcome outcome;
  outcome.plots["synthesis"] = json::array();
  for (const PathWalk& w : walks())
    if (const auto gait = record_walk(model, w, case_name, captures, outcome))
      add_edge_scores(w.label, *gait, range, outcome.scores);
  add_cadence_ratio("line-10m-1.6", "line-10m-0.8", "cadence_ratio_1.6_over_0.8", outcome.scores);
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
