// The suite's locomotion cases (groups.hpp): learn, drive with a held-out pelvis, judge against
// the baselines of `locoid eval` (metrics/capture_evaluation.hpp).

#include <cmath>
#include <numbers>
#include <string>

#include "metrics/capture_evaluation.hpp"
#include "reference/io/bvh.hpp"
#include "reference/locomotion/learn.hpp"
#include "reference/locomotion/synthesize.hpp"
#include "suite/cases/builders.hpp"
#include "suite/cases/groups.hpp"
#include "suite/results/score_json.hpp"
#include "synthetic/walker.hpp"

namespace locoid::suite {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

constexpr double kDegPerRad = 180.0 / std::numbers::pi;
constexpr int kStickFrames = 10;

// Exp-map components shown as curves: (chain, joint position in the chain, component).
struct Curve {
  Chain chain;
  int joint;
  int component;
};
constexpr Curve kCurves[] = {{Chain::kRightLeg, 0, 0},
                             {Chain::kRightLeg, 1, 0},
                             {Chain::kLeftLeg, 1, 0},
                             {Chain::kRightArm, 1, 0},
                             {Chain::kSpine, 0, 0}};

// plots.locomotion for one evaluated capture (docs/results_schema.md).
json locomotion_plot(const LocomotionModel& model,
                     const Capture& capture,
                     const metrics::CaptureEvaluation& eval) {
  const Replay replay = replay_capture(model, capture);
  const GaitSignals& g = replay.signals;
  const Walk& walk = replay.walk;
  json curves = json::array();
  for (const Curve& c : kCurves) {
    const Chain k = c.chain;
    const std::vector<int>& joints = model.chains.chain(c.chain);
    if (c.joint >= static_cast<int>(joints.size())) continue;
    const Eigen::Index row = 3 * c.joint + c.component;
    std::vector<double> captured, synthesized;
    for (Eigen::Index t = 0; t < g.chains[k].cols(); ++t) {
      captured.push_back(g.chains[k](row, t) * kDegPerRad);
      synthesized.push_back(walk.chains[k](row, t) * kDegPerRad);
    }
    curves.push_back(
        {{"joint", model.skeleton.joint(joints[static_cast<std::size_t>(c.joint)]).name},
         {"component", std::string(1, "xyz"[c.component])},
         {"captured_deg", captured},
         {"model_deg", synthesized}});
  }
  const Motion motion = walk_motion(model, walk);
  json names = json::array(), parents = json::array(), frames = json::array();
  for (const Joint& j : model.skeleton.joints()) {
    names.push_back(j.name);
    parents.push_back(j.parent);
  }
  for (int i = 0; i < kStickFrames; ++i) {
    const int f = motion.frames() <= 1 ? 0 : i * (motion.frames() - 1) / (kStickFrames - 1);
    const Pose pose = forward_kinematics(model.skeleton, motion, f);
    json points = json::array();
    for (const Eigen::Vector3d& p : pose.world_p) {
      const Eigen::Vector3d m = p * model.meters_per_unit;
      points.push_back({m.x(), m.y(), m.z()});
    }
    frames.push_back(points);
  }
  const auto foot = [](const auto& m, const auto& c) {
    return json{{"model", m.skate_ratio},
                {"captured", c.skate_ratio},
                {"model_speed_cm_s", number_or_null(m.contact_speed_cm_s)},
                {"captured_speed_cm_s", number_or_null(c.contact_speed_cm_s)}};
  };
  const auto& model_feet = eval.model.footskate;
  const auto& captured_feet = eval.captured_footskate;
  return {{"frame_time_s", model.frame_time_s},
          {"capture", capture.name},
          {"joint_curves", curves},
          {"footskate",
           {{"left", foot(model_feet.left, captured_feet.left)},
            {"right", foot(model_feet.right, captured_feet.right)}}},
          {"stick_figure", {{"joint_names", names}, {"parents", parents}, {"frames", frames}}}};
}

// Learns from `training`, evaluates every held-out capture; the scores are means over them.
CaseOutcome learn_and_evaluate(const std::vector<Capture>& training,
                               const std::vector<Capture>& held_out) {
  const LocomotionModel model = learn_locomotion(training, {});
  CaseOutcome outcome;
  const auto add = [&outcome, &held_out](const std::string& name, double value) {
    outcome.scores[name] += value / static_cast<double>(held_out.size());
  };
  std::vector<metrics::CaptureEvaluation> evaluations;
  for (const Capture& c : held_out) {
    const metrics::CaptureEvaluation e = metrics::evaluate_capture(model, c, {});
    add("model_joint_angle_mean_deg", e.model.joint_angle.all.mean_deg);
    add("model_joint_angle_p95_deg", e.model.joint_angle.all.p95_deg);
    add("foot_locked_joint_angle_mean_deg", e.model_foot_locked.joint_angle.all.mean_deg);
    add("foot_lock_joint_angle_change_deg",
        std::abs(e.model_foot_locked.joint_angle.all.mean_deg - e.model.joint_angle.all.mean_deg));
    add("foot_locked_footskate_ratio", e.model_foot_locked.footskate.skate_ratio);
    add("mean_pose_joint_angle_mean_deg", e.baseline_mean_pose.joint_angle.all.mean_deg);
    add("nearest_trial_joint_angle_mean_deg", e.baseline_nearest_trial.joint_angle.all.mean_deg);
    add("model_position_error_mm", e.model.position_error_mm);
    add("model_footskate_ratio", e.model.footskate.skate_ratio);
    add("captured_footskate_ratio", e.captured_footskate.skate_ratio);
    // The gait metrics' stance figures (worse foot) of what `walk --pelvis-from` writes and of
    // the capture: judged on the procedural replay only (procedural_case), not on the real
    // captures, whose replayed turns' outer feet slide.
    for (const auto& [prefix, gait] :
         {std::pair{"foot_locked_", &e.model_foot_locked.gait}, {"captured_", &e.captured_gait}}) {
      add(std::string(prefix) + "stance_speed_median_cm_s",
          metrics::worse_stance_speed_cm_s(*gait));
      add(std::string(prefix) + "still_fraction", metrics::worse_still_fraction(*gait));
    }
    evaluations.push_back(e);
  }
  outcome.scores["model_over_mean_pose"] = outcome.scores["model_joint_angle_mean_deg"] /
                                           outcome.scores["mean_pose_joint_angle_mean_deg"];
  outcome.plots["locomotion"] = locomotion_plot(model, held_out.front(), evaluations.front());
  return outcome;
}

SuiteCase procedural_case() {
  SuiteCase c;
  c.name = "locomotion/procedural";
  c.group = "locomotion";
  c.description =
      "learn the locomotion model from 8 procedural walks (30 fps), drive it with a 9th walk's "
      "pelvis: joint-angle error well below the mean pose's, footskate near the ground truth's";
  c.quick = true;
  c.reference_only = true;
  c.parameters = {{"trials", 9}, {"held_out", 1}, {"seed", 11}, {"fps", 30}};
  // Measured: 2.8 deg against 6.3 for the mean pose (tests/reference/locomotion bound: 4 deg,
  // half the mean pose). Footskate: measured 0.21 (the ground truth has 0); the bound 0.3 is what
  // the GMD ratio gives the real Bandai captures themselves (0.29-0.35), i.e. no worse than
  // motion capture.
  // The foot-contact cleanup's change of the joint-angle error is judged on the real captures
  // (locomotion/bandai); here it is reported: measured 0.53 deg (2.75 raw, 3.27 locked), the
  // procedural walker's feet being planted harder than the model's IK can follow.
  // The foot-locked stance speed, measured 2.80 cm/s (2.49 with two BLAS threads: one contact
  // decision of the lock differs), is held to the synthesis cases' planted-foot bound, 10 cm/s:
  // judged by a max, its fall is no regression against a baseline and a rise may use the
  // baseline's floor (kBoundFloor), where unjudged it had to stay within 10 % (issue 26).
  c.thresholds = {at_most("model_joint_angle_mean_deg", 4.0),
                  at_most("model_over_mean_pose", 0.5),
                  at_most("model_footskate_ratio", 0.3),
                  at_most("foot_locked_stance_speed_median_cm_s", 10.0)};
  c.reported = {"foot_lock_joint_angle_change_deg",
                "foot_locked_joint_angle_mean_deg",
                "foot_locked_footskate_ratio",
                "mean_pose_joint_angle_mean_deg",
                "nearest_trial_joint_angle_mean_deg",
                "model_joint_angle_p95_deg",
                "model_position_error_mm",
                "captured_footskate_ratio"};
  c.run = [](const Implementation&) {
    std::vector<Capture> trials;
    for (synthetic::WalkerParams p : synthetic::random_walker_params(9, 11)) {
      p.frame_time_s = 1.0 / 30.0;
      synthetic::WalkTrial t = synthetic::make_walk_trial(p);
      trials.push_back({"procedural " + std::to_string(trials.size()), t.skeleton, t.motion});
    }
    const std::vector<Capture> held_out = {trials.back()};
    trials.pop_back();
    return learn_and_evaluate(trials, held_out);
  };
  return c;
}

SuiteCase bandai_case(const fs::path& dir) {
  SuiteCase c;
  c.name = "locomotion/bandai";
  c.group = "locomotion";
  c.description =
      "learn from 7 Bandai walks (both turns, normal 001-005), evaluate on normal 006-008: the "
      "model's joint-angle error below the mean pose's";
  c.reference_only = true;
  c.parameters = {{"data", dir.string()}};
  // The foot-contact cleanup may move the joint-angle error by at most 0.75 deg: it plants the
  // feet, it must not change the gait. The synthesis issue's 0.5 held a cleanup that left these
  // replays' stance toes sliding at 13 cm/s (0.43 deg); planting them (the support rule, the
  // captures' stance height and swing profile, docs/locomotion.md) costs 0.63 deg, with 0 cm/s.
  // Without the support rule 0.47 and 11 cm/s, without the swing lift 0.52 and 3 cm/s.
  c.thresholds = {at_most("model_over_mean_pose", 1.0),
                  at_most("foot_lock_joint_angle_change_deg", 0.75)};
  c.reported = {"model_joint_angle_mean_deg",
                "foot_locked_joint_angle_mean_deg",
                "foot_locked_footskate_ratio",
                "mean_pose_joint_angle_mean_deg",
                "nearest_trial_joint_angle_mean_deg",
                "model_position_error_mm",
                "model_footskate_ratio",
                "captured_footskate_ratio"};
  c.run = [dir](const Implementation&) {
    const auto read = [&dir](const std::string& name) {
      io::BvhFile f = io::read_bvh(dir / name);
      return Capture{name, std::move(f.skeleton), std::move(f.motion)};
    };
    std::vector<Capture> training = {read("dataset-2_walk-turn-left_normal_001.bvh"),
                                     read("dataset-2_walk-turn-right_normal_001.bvh")};
    for (int i = 1; i <= 5; ++i)
      training.push_back(read("dataset-2_walk_normal_00" + std::to_string(i) + ".bvh"));
    std::vector<Capture> held_out;
    for (int i = 6; i <= 8; ++i)
      held_out.push_back(read("dataset-2_walk_normal_00" + std::to_string(i) + ".bvh"));
    return learn_and_evaluate(training, held_out);
  };
  return c;
}

}  // namespace

Notes add_locomotion_cases(Battery& battery) {
  battery.cases.push_back(procedural_case());
  const std::optional<fs::path>& data = battery.data_dir;
  const fs::path dir = data ? *data / "mocap" / "bandai_namco_dataset2" : fs::path();
  if (data && fs::exists(dir / "dataset-2_walk_normal_008.bvh")) {
    battery.cases.push_back(bandai_case(dir));
    return {};
  }
  return {missing_data_note(
      "locomotion/bandai", "the Bandai walks", data, fs::path("mocap") / "bandai_namco_dataset2")};
}

}  // namespace locoid::suite
