/// @file
/// What the suite's synthesis and generality cases share (synthesis.cpp, generality.cpp): the
/// standard paths, one walk of a learned model along a path scored by the gait metrics, and its
/// plots.synthesis record (docs/results_schema.md) with the walk's BVH.
#pragma once

#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "metrics/gait_metrics.hpp"
#include "reference/locomotion/capture.hpp"
#include "reference/locomotion/locomotion_model.hpp"
#include "reference/locomotion/path.hpp"
#include "suite/case.hpp"

namespace locoid::suite {

/// One walk of a case: a path (or a duration on a line) at a speed.
struct PathWalk {
  std::string label;
  Path path;
  double speed_m_s;       ///< 0: the model's mean training speed
  double duration_s = 0;  ///< > 0: `path` is a line walked for this long at the walk's speed
};

Path line_path(double length_m);
/// 2 m of straight walking before and after the arc, so that the turn is walked in a stride.
Path arc_path(double radius_m, double angle_deg);
/// Two cubic Beziers, a left and then a right bend of about 60 degrees each over 8 m.
Path s_curve_path();

/// What a case says about one walk: its gait metrics, its plots.synthesis record and its BVH.
struct WalkResult {
  metrics::GaitMetrics gait;
  int frozen_frames = 0;  ///< frames equal to the previous one to the last bit (a stuck cascade)
  nlohmann::json record;
  std::string bvh;
};

/// Measures `motion` (on the model's skeleton) on the model's training floor and makes its
/// record, labelled `label`, its BVH at "<case_name>/<label>.bvh".
WalkResult measure_motion(const LocomotionModel& model,
                          const std::string& label,
                          double speed_m_s,
                          const Motion& motion,
                          const std::string& case_name,
                          const nlohmann::json& captures);

/// Walks `model` along `w` as `locoid walk` does (synthesize_along_path, foot lock on) and
/// measures it on the model's training floor. Throws what synthesize_along_path throws (a walk
/// the model refuses).
WalkResult walk_and_measure(const LocomotionModel& model,
                            const PathWalk& w,
                            const std::string& case_name,
                            const nlohmann::json& captures);

/// The speed, cadence and step length of each capture, as the report plots them beside the walks.
nlohmann::json capture_points(const std::vector<Capture>& captures);

/// How far a start or an end may exceed the range it is held to (edge_scores): one window's
/// peak knee flexion or toe height against another's varies by up to 16 % in a walk with no kick
/// (the last second after a 180 deg arc, measured), and a kick, what the bound is for, goes 1.5x
/// and more (the kick test of metrics' tests: 110 deg against 65).
inline constexpr double kEdgeTolerance = 1.25;

/// The gait metrics of a capture on the model's skeleton, measured on the model's training floor
/// (as the walks are).
metrics::GaitMetrics capture_gait(const LocomotionModel& model, const Capture& capture);

/// The captures' largest knee flexion (deg) and toe height above the model's floor (cm).
struct CapturedRange {
  double knee_max_deg = 0, toe_height_max_cm = 0;
};
CapturedRange captured_range(const LocomotionModel& model, const std::vector<Capture>& captures);

/// A clean start and end: "<label>.{start,end}_{knee,toe}_vs_range", the first and last second's
/// largest knee flexion and toe height over the larger of the captured range and the walk's own
/// middle (faster walking than the captures' lifts the toe higher all along: procedural at 1.3x
/// its mean speed, 1.55x the captured; a kick only at an edge). At most kEdgeTolerance.
void add_edge_scores(const std::string& label,
                     const metrics::GaitMetrics& g,
                     const CapturedRange& range,
                     std::map<std::string, double>& scores);

/// walk_and_measure, recorded in `outcome`: its gait_summary figures (add_walk_scores), its BVH
/// file and its plots.synthesis record. A walk the synthesis refuses has no scores (its thresholds
/// then fail as missing) and plots.synthesis_errors says why: the result is empty.
std::optional<metrics::GaitMetrics> record_walk(const LocomotionModel& model,
                                                const PathWalk& w,
                                                const std::string& case_name,
                                                const nlohmann::json& captures,
                                                CaseOutcome& outcome);

/// `ratio` = the cadence of walk `fast` over that of walk `slow`, only when both were walked (a
/// missing ratio fails as missing rather than as 0 / x).
void add_cadence_ratio(const std::string& fast,
                       const std::string& slow,
                       const std::string& ratio,
                       std::map<std::string, double>& scores);

/// Adds the walk's gait_summary figures and frozen frames as "<label>.<figure>".
void add_walk_scores(const std::string& label,
                     const WalkResult& r,
                     std::map<std::string, double>& scores);

}  // namespace locoid::suite
