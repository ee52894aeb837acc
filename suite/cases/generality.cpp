// The suite's generality cases (groups.hpp): does `locoid learn` + `locoid walk` at the defaults
// work on a capture set it was not developed on? Each case learns from a training split of one
// set, walks the standard paths at the set's mean speed and at 0.8x / 1.3x, and judges the
// walks against that set's held-out captures, measured by the same gait metrics on the same
// floor (metrics/gait_metrics.hpp). Bounds: relative to the captures (issue 25), so that no
// figure of one actor or skeleton is built in; docs/suite.md, "generality".

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

#include "metrics/capture_evaluation.hpp"
#include "metrics/own_walk.hpp"
#include "reference/io/bvh.hpp"
#include "reference/locomotion/learn.hpp"
#include "reference/locomotion/walking_part.hpp"
#include "suite/cases/builders.hpp"
#include "suite/cases/groups.hpp"
#include "suite/cases/walk_records.hpp"
#include "synthetic/walker.hpp"

namespace locoid::suite {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

constexpr double kSpeedFactors[] = {0.8, 1.0, 1.3};
/// Every kHeldOutEvery-th capture (sorted by name) is held out: a quarter of the set.
constexpr std::size_t kHeldOutEvery = 4;
/// A captured turn needs this many turning frames to stand as the set's turn figure (1 s at
/// 30 fps): a straight walk's few frames of heading wobble are not a turn.
constexpr int kMinTurnFrames = 30;
/// The smallest turn figure a walk is held to when the set's captures turn less (or not at
/// all), degrees: the pelvis yaw and trunk lean of straight captured walking over its wobbly
/// frames (Bandai straight walks: 0.5-1.8 deg).
constexpr double kTurnFloorDeg = 2.0;

/// One capture set: its name (the case is "generality/<name>") and where its files are.
struct CaptureSet {
  std::string name;
  std::string what;               ///< for the description and the missing-data note
  std::vector<fs::path> folders;  ///< under the data folder's mocap/; empty: procedural
  double procedural_fps = 0;      ///< > 0: 8 procedural walks at this rate
};

std::vector<CaptureSet> capture_sets() {
  return {
      {"bandai-normal",
       "the Bandai actor's normal walks (dataset 2 and its more walks)",
       {"bandai_namco_dataset2", "bandai_namco_dataset2_more"}},
      {"active", "the Bandai actor's active walks", {"bandai_namco_dataset2_styles/active"}},
      {"elderly", "the Bandai actor's elderly walks", {"bandai_namco_dataset2_styles/elderly"}},
      {"exhausted",
       "the Bandai actor's exhausted walks",
       {"bandai_namco_dataset2_styles/exhausted"}},
      {"youthful", "the Bandai actor's youthful walks", {"bandai_namco_dataset2_styles/youthful"}},
      {"actor2", "the second Bandai actor's walks (dataset 1)", {"bandai_namco_dataset1"}},
      {"cmu-131", "CMU subject 131's walk (31 joints, 120 fps)", {"cmu_subject131_bvh11"}},
      {"procedural-30", "8 procedural walks at 30 fps", {}, 30},
      {"procedural-60", "8 procedural walks at 60 fps", {}, 60},
      {"procedural-120", "8 procedural walks at 120 fps", {}, 120},
  };
}

std::vector<fs::path> set_files(const fs::path& data, const CaptureSet& set) {
  std::vector<fs::path> files;
  for (const fs::path& folder : set.folders) {
    const fs::path dir = data / "mocap" / folder;
    if (!fs::is_directory(dir)) continue;
    for (const fs::directory_entry& e : fs::directory_iterator(dir))
      if (e.path().extension() == ".bvh") files.push_back(e.path());
  }
  std::sort(files.begin(), files.end(), [](const fs::path& a, const fs::path& b) {
    return a.filename() < b.filename();
  });
  return files;
}

struct Split {
  std::vector<Capture> training, held_out;
};

/// A quarter held out; a set of one capture is judged against that capture itself (it says so
/// in the case's description).
Split split(std::vector<Capture> captures) {
  Split s;
  if (captures.size() == 1) {
    s.training = captures;
    s.held_out = std::move(captures);
    return s;
  }
  for (std::size_t i = 0; i < captures.size(); ++i)
    (i % kHeldOutEvery == kHeldOutEvery - 1 || (captures.size() < kHeldOutEvery && i == 1)
         ? s.held_out
         : s.training)
        .push_back(std::move(captures[i]));
  return s;
}

std::vector<Capture> procedural_captures(double fps) {
  std::vector<Capture> trials;
  for (synthetic::WalkerParams p : synthetic::random_walker_params(8, 11)) {
    p.frame_time_s = 1.0 / fps;
    synthetic::WalkTrial t = synthetic::make_walk_trial(p);
    trials.push_back({"procedural " + std::to_string(trials.size()), t.skeleton, t.motion});
  }
  return trials;
}

/// The set's own figures, what its walks are judged against: medians over the held-out
/// captures, their largest knee flexion and toe height (the captured range of a start or an
/// end), and the largest turn figures of any capture of the set that turns.
struct CapturedFigures {
  double cadence = 0, knee_range = 0, swing_clearance = 0, stance_speed = 0;
  CapturedRange range;
  double pelvis_into_turn = kTurnFloorDeg, trunk_lean = kTurnFloorDeg;
};

CapturedFigures captured_figures(const LocomotionModel& model, const Split& s) {
  CapturedFigures f;
  std::vector<double> cadence, knee, clearance, stance;
  for (const Capture& c : s.held_out) {
    const metrics::GaitMetrics g = capture_gait(model, c);
    cadence.push_back(g.cadence_steps_min);
    knee.push_back(g.knee_range_deg);
    clearance.push_back(metrics::swing_clearance_cm(g));
    stance.push_back(metrics::worse_stance_speed_cm_s(g));
  }
  f.range = captured_range(model, s.held_out);
  f.cadence = metrics::median_of_finite(cadence);
  f.knee_range = metrics::median_of_finite(knee);
  f.swing_clearance = metrics::median_of_finite(clearance);
  f.stance_speed = metrics::median_of_finite(stance);
  for (const std::vector<Capture>* part : {&s.training, &s.held_out})
    for (const Capture& c : *part) {
      const metrics::GaitMetrics g = capture_gait(model, c);
      if (g.turning_frames < kMinTurnFrames) continue;
      f.pelvis_into_turn = std::max(f.pelvis_into_turn, std::abs(g.pelvis_into_turn_deg));
      f.trunk_lean = std::max(f.trunk_lean, std::abs(g.trunk_lean_deg));
    }
  return f;
}

struct StandardPath {
  std::string name;
  Path path;
  bool turns;
};

std::vector<StandardPath> standard_paths() {
  return {{"line-10m", line_path(10), false},
          {"line-60m", line_path(60), false},
          {"s-curve", s_curve_path(), true},
          {"arc-90-r2", arc_path(2, 90), true},
          {"arc-180-r1", arc_path(1, 180), true}};
}

std::string factor_label(double factor) {
  return factor == 0.8 ? "x0.8" : factor == 1.0 ? "x1.0" : "x1.3";
}

std::string walk_label(const StandardPath& p, double factor) {
  return p.name + "-" + factor_label(factor);
}

/// The stance toe median a walk may have: 10 cm/s (issue 25's bound), or kEdgeTolerance x the
/// held-out captures' median where that is larger. Real captures exceed 10 cm/s by this measure
/// (the toe within 5 cm of the floor includes the first and last frames of a swing): the
/// youthful walks' held-out captures 13-15 cm/s, the active walks' 9-11; a walk is not asked to
/// plant its feet better than the captures it is compared with. A sliding walk (the active
/// model's before the swing lift: 17-33 cm/s, the actor2 glide 82) still fails.
double allowed_stance_speed_cm_s(const CapturedFigures& f) {
  return std::isfinite(f.stance_speed) ? std::max(10.0, kEdgeTolerance * f.stance_speed) : 10.0;
}

/// The walk's figures against the set's ("<label>.<figure>_vs_captured"): ratios, so that one
/// bound holds for every set.
void add_relative_scores(const std::string& label,
                         const metrics::GaitMetrics& g,
                         const CapturedFigures& f,
                         bool turns,
                         std::map<std::string, double>& scores) {
  const auto score = [&](const std::string& name, double value) {
    scores[label + "." + name + "_vs_captured"] = value;
  };
  score("cadence", g.cadence_steps_min / f.cadence);
  score("knee_range", g.knee_range_deg / f.knee_range);
  score("swing_clearance", metrics::swing_clearance_cm(g) / f.swing_clearance);
  scores[label + ".stance_speed_vs_allowed"] =
      metrics::worse_stance_speed_cm_s(g) / allowed_stance_speed_cm_s(f);
  add_edge_scores(label, g, f.range, scores);
  if (turns) {
    score("pelvis_into_turn", std::abs(g.pelvis_into_turn_deg) / f.pelvis_into_turn);
    score("trunk_lean", std::abs(g.trunk_lean_deg) / f.trunk_lean);
  }
}

/// Leave-one-out replay: each held-out capture's pelvis drives the model (`locoid eval`); its
/// joint-angle error over the mean pose's along the same path must be below 1.
void add_replay_scores(const LocomotionModel& model,
                       const Split& s,
                       std::map<std::string, double>& scores) {
  double worst = 0;
  for (const Capture& c : s.held_out) {
    const metrics::CaptureEvaluation e = metrics::evaluate_capture(model, c, {});
    const double ratio =
        e.model.joint_angle.all.mean_deg / e.baseline_mean_pose.joint_angle.all.mean_deg;
    scores["replay." + c.name + ".vs_mean_pose"] = ratio;
    worst = std::max(worst, ratio);
  }
  scores["replay_worst_vs_mean_pose"] = worst;
}

/// The walking parts of `captures` (walking_part.hpp), what learn trains on and so what its
/// walks are compared with.
std::vector<Capture> walking_parts(const LocomotionModel& model,
                                   const std::vector<Capture>& captures) {
  std::vector<Capture> parts;
  for (const Capture& c : captures) {
    std::vector<PreparedCapture> of_c = locoid::walking_parts(pose_pelvis(c, model.chains.pelvis),
                                                              model.chains,
                                                              model.meters_per_unit,
                                                              "generality: " + c.name);
    for (std::size_t k = 0; k < of_c.size(); ++k) {
      parts.push_back(std::move(of_c[k].capture));
      // One name per part: the replay scores and the report's files are keyed by it.
      if (of_c.size() > 1) parts.back().name += "-part" + std::to_string(k + 1);
    }
  }
  return parts;
}

CaseOutcome generality_outcome(const std::string& case_name, std::vector<Capture> captures) {
  const Split whole = split(std::move(captures));
  const LocomotionModel model = learn_locomotion(whole.training, {});
  const Split s{walking_parts(model, whole.training), walking_parts(model, whole.held_out)};
  const CapturedFigures f = captured_figures(model, s);
  CaseOutcome outcome;
  outcome.scores["captured.cadence_steps_min"] = f.cadence;
  outcome.scores["captured.knee_range_deg"] = f.knee_range;
  outcome.scores["captured.swing_clearance_cm"] = f.swing_clearance;
  outcome.scores["captured.stance_speed_median_cm_s"] = f.stance_speed;
  outcome.scores["allowed.stance_speed_median_cm_s"] = allowed_stance_speed_cm_s(f);
  outcome.scores["captured.pelvis_into_turn_deg"] = f.pelvis_into_turn;
  outcome.scores["captured.trunk_lean_deg"] = f.trunk_lean;
  outcome.scores["training.mean_speed_m_s"] = model.mean_speed_m_s;
  const json points = capture_points(s.held_out);
  outcome.plots["synthesis"] = json::array();
  for (const Capture& c : s.held_out) {
    // The captures beside the walks in the report: same records, labelled by file.
    WalkResult r = measure_motion(
        model, "captured-" + c.name, model.mean_speed_m_s, c.motion, case_name, points);
    outcome.files[r.record["bvh"].get<std::string>()] = std::move(r.bvh);
    outcome.plots["synthesis"].push_back(std::move(r.record));
  }
  for (const StandardPath& p : standard_paths())
    for (double factor : kSpeedFactors) {
      const PathWalk w{walk_label(p, factor), p.path, factor * model.mean_speed_m_s};
      if (const auto gait = record_walk(model, w, case_name, points, outcome))
        add_relative_scores(w.label, *gait, f, p.turns, outcome.scores);
    }
  add_cadence_ratio("line-10m-x1.3", "line-10m-x0.8", "cadence_ratio_1.3_over_0.8", outcome.scores);
  add_replay_scores(model, s, outcome.scores);
  return outcome;
}

/// The bounds of issue 25, each against the set's own captures:
/// - every walk plants its feet and alternates them: stance toe median <= 10 cm/s or the held-out
///   captures' own (allowed_stance_speed_cm_s), each foot
///   still >= 30 % of the frames, no foot down in <= 2 % of the frames, the feet's swing counts
///   within 1 of each other, no frozen frame; its start and end within the captured range
///   (knee flexion and toe height at most kEdgeTolerance x the captures' largest, or the walk's
///   own middle's where that is larger: a faster walk than the captures');
/// - at the set's mean speed the gait is the set's: cadence within 10 %, knee range per stride
///   within 20 %, swing toe clearance within 40 % of the held-out captures' medians;
/// - turns no more than the captures do: pelvis yaw and trunk lean into the turn at most 1.5x
///   the set's largest (kTurnFloorDeg where it turns less);
/// - cadence follows speed: cadence(1.3x) / cadence(0.8x) >= 1.15 (walking's cadence-speed
///   relation, docs/locomotion.md, gives 1.27 for this speed ratio);
/// - the model replays every held-out capture better than its mean pose does.
std::vector<Threshold> generality_thresholds() {
  std::vector<Threshold> t = {at_least("cadence_ratio_1.3_over_0.8", 1.15),
                              at_most("replay_worst_vs_mean_pose", 1.0)};
  for (const StandardPath& p : standard_paths())
    for (double factor : kSpeedFactors) {
      const std::string w = walk_label(p, factor) + ".";
      t.push_back(at_most(w + "stance_speed_vs_allowed", 1.0));
      t.push_back(at_least(w + "still_fraction", 0.30));
      t.push_back(at_most(w + "airborne_fraction", 0.02));
      t.push_back(at_most(w + "swing_count_difference", 1.0));
      t.push_back(at_most(w + "frozen_frames", 0.0));
      for (const char* edge : {"start_knee", "start_toe", "end_knee", "end_toe"})
        t.push_back(at_most(w + edge + "_vs_range", kEdgeTolerance));
      if (factor == 1.0)
        for (const metrics::GaitBound& b : metrics::kGaitBounds)
          t.push_back({.score = w + b.score + "_vs_captured", .min = b.min, .max = b.max});
      if (p.turns) {
        t.push_back(at_most(w + "pelvis_into_turn_vs_captured", 1.5));
        t.push_back(at_most(w + "trunk_lean_vs_captured", 1.5));
      }
    }
  return t;
}

SuiteCase generality_case(const CaptureSet& set, std::size_t captures) {
  SuiteCase c;
  c.name = "generality/" + set.name;
  c.group = "generality";
  c.description =
      "learn at the defaults from " + set.what +
      (captures == 1 ? " (one capture: judged against itself)" : " (every 4th capture held out)") +
      ", walk 10 m and 60 m lines, an S-curve and arcs of 90 deg (r = 2 m) and 180 "
      "deg (r = 1 m) at its mean speed and 0.8x / 1.3x: judged against its own "
      "captures";
  c.reference_only = true;
  c.thresholds = generality_thresholds();
  for (const char* s : {"captured.cadence_steps_min",
                        "captured.knee_range_deg",
                        "captured.swing_clearance_cm",
                        "captured.stance_speed_median_cm_s",
                        "allowed.stance_speed_median_cm_s",
                        "training.mean_speed_m_s"})
    c.reported.emplace_back(s);
  return c;
}

}  // namespace

Notes add_generality_cases(Battery& battery) {
  std::vector<std::string> missing;
  const std::optional<fs::path>& data = battery.data_dir;
  for (const CaptureSet& set : capture_sets()) {
    if (set.procedural_fps > 0) {
      SuiteCase c = generality_case(set, 8);
      c.parameters = {{"trials", 8}, {"seed", 11}, {"fps", set.procedural_fps}};
      c.run = [name = c.name, fps = set.procedural_fps](const Implementation&) {
        return generality_outcome(name, procedural_captures(fps));
      };
      battery.cases.push_back(std::move(c));
      continue;
    }
    const std::vector<fs::path> files = data ? set_files(*data, set) : std::vector<fs::path>{};
    if (files.empty()) {
      missing.push_back(set.name);
      continue;
    }
    SuiteCase c = generality_case(set, files.size());
    c.parameters = {{"captures", files.size()}};
    c.run = [name = c.name, files](const Implementation&) {
      std::vector<Capture> captures;
      for (const fs::path& f : files) {
        io::BvhFile b = io::read_bvh(f);
        captures.push_back({f.filename().string(), std::move(b.skeleton), std::move(b.motion)});
      }
      return generality_outcome(name, std::move(captures));
    };
    battery.cases.push_back(std::move(c));
  }
  if (missing.empty()) return {};
  // One line for the group, naming each case it leaves out ("a, b and c").
  std::string names;
  for (std::size_t i = 0; i < missing.size(); ++i)
    names += (i == 0                    ? ""
              : i + 1 == missing.size() ? " and "
                                        : ", ") +
             ("generality/" + missing[i]);
  return {missing_data_note(names, "their capture sets", data, "mocap")};
}

}  // namespace locoid::suite
