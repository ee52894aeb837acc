#include "cli/walk_command.hpp"

#include <cmath>
#include <iomanip>
#include <iostream>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <utility>

#include "cli/option_values.hpp"
#include "reference/io/bvh.hpp"
#include "reference/io/locomotion_model_file.hpp"
#include "reference/io/path_json.hpp"
#include "reference/locomotion/capture.hpp"
#include "reference/locomotion/model_signals.hpp"
#include "reference/locomotion/synthesize.hpp"
#include "reference/locomotion/tuning.hpp"
#include "reference/skeleton/motion_ops.hpp"

namespace locoid::cli {
namespace {

Capture read_capture(const std::string& file) {
  io::BvhFile f = io::read_bvh(file);
  return {file, std::move(f.skeleton), std::move(f.motion)};
}

/// The checks of the flags, before anything is read.
void check_walk_args(const WalkArgs& a, bool along_path) {
  if (along_path == !a.pelvis_from.empty())
    throw std::invalid_argument(
        "walk: expected exactly one of --path PATH.json and --pelvis-from CAPTURE.bvh, got " +
        std::string(along_path ? "both" : "neither"));
  require(std::isfinite(a.speed) && a.speed >= 0,
          "--speed",
          "a speed > 0 m/s",
          std::to_string(a.speed));
  require(std::isfinite(a.fps) && a.fps >= 0, "--fps", "a frame rate > 0", std::to_string(a.fps));
  if (!a.pelvis_from.empty() && a.speed > 0)
    throw std::invalid_argument("walk: --speed applies to --path only (the capture sets its own)");
  if (a.pelvis_from.empty() && !a.pelvis_window.empty())
    throw std::invalid_argument("walk: --pelvis-window applies to --pelvis-from only");
  if (!a.pelvis_window.empty() && a.pelvis_window.size() != 2)
    throw std::invalid_argument(
        "walk: --pelvis-window: expected START END (two times in seconds), got " +
        std::to_string(a.pelvis_window.size()) + " values");
}

// The --pelvis-from capture, cut to --pelvis-window when given.
Capture pelvis_capture(const WalkArgs& a) {
  Capture capture = read_capture(a.pelvis_from);
  if (a.pelvis_window.empty()) return capture;
  try {
    capture.motion = time_window(capture.motion, a.pelvis_window[0], a.pelvis_window[1]);
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument("walk: --pelvis-window on " + a.pelvis_from + ": " + e.what());
  }
  return capture;
}

}  // namespace

WalkResult synthesize_walk(const LocomotionModel& learned,
                           const WalkArgs& a,
                           const std::optional<Path>& given_path) {
  const bool along_path = given_path || !a.path.empty();
  check_walk_args(a, along_path);
  // --tune overrides the walk-time values the model recorded, on a copy.
  std::optional<LocomotionModel> tuned;
  if (!a.tune.empty()) {
    tuned = learned;
    apply_tuning(tuned->tuning, a.tune, true, "walk");
  }
  const LocomotionModel& model = tuned ? *tuned : learned;
  std::optional<GaitSignals> start_pose;
  if (!a.start_pose.empty()) start_pose = model_signals(model, read_capture(a.start_pose));
  const SynthesisOptions options{.speed_m_s = a.speed,
                                 .start_pose = start_pose ? &*start_pose : nullptr,
                                 .foot_lock = !a.no_foot_lock};
  WalkResult out;
  if (along_path) {
    out.motion = synthesize_along_path(
        model, given_path ? *given_path : io::read_path_json(a.path), options);
  } else {
    const PelvisDrive drive = pelvis_drive(model, pelvis_capture(a));
    out.motion = synthesize_from_pelvis(model, drive, options);
    out.pelvis_scale = drive.scale;
  }
  // --pelvis-from uses no zig-zag model.
  out.initial = !a.start_pose.empty() ? "eq. (16) on " + a.start_pose
                : !along_path         ? "zero, warmed up on two strides"
                              : "zero, warmed up on one stride (zig-zag: nearest training trial)";
  if (a.fps > 0) out.motion = resample(model.skeleton, out.motion, 1.0 / a.fps);
  return out;
}

namespace {

void run_walk(const WalkArgs& a) {
  check_walk_args(a, !a.path.empty());  // before reading anything
  const LocomotionModel model = io::read_locomotion_model(a.model);
  const WalkResult result = synthesize_walk(model, a);
  const Motion& motion = result.motion;
  io::write_bvh_file(a.out, model.skeleton, motion);
  std::cerr << "locoid: wrote " << a.out << " (" << motion.frames() << " frames at "
            << std::setprecision(4) << 1.0 / motion.frame_time_s << " fps, initial states "
            << result.initial;
  if (!a.pelvis_from.empty())
    std::cerr << ", " << a.pelvis_from << "'s pelvis trajectory scaled by " << result.pelvis_scale;
  std::cerr << ")\n";
}

}  // namespace

void add_walk_command(CLI::App& app) {
  auto args = std::make_shared<WalkArgs>();
  CLI::App* cmd = app.add_subcommand(
      "walk", "Synthesize walking along a path (or a captured pelvis trajectory) as BVH");
  cmd->add_option("WALK", args->model, "locomotion model file (from locoid learn)")->required();
  cmd->add_option("--path", args->path, "path JSON: lines, arcs, Beziers (see README)");
  cmd->add_option("--pelvis-from",
                  args->pelvis_from,
                  "BVH capture (any skeleton) whose pelvis trajectory drives the model, scaled to "
                  "the training's pelvis height");
  cmd->add_option("--pelvis-window",
                  args->pelvis_window,
                  "START END: walk only these seconds of the --pelvis-from capture (e.g. its "
                  "walking part)")
      ->expected(2);
  cmd->add_option("--start-pose",
                  args->start_pose,
                  "BVH clip on the learned skeleton: initial states by eq. (16) from its first "
                  "frames (default: the training trial nearest in speed)");
  cmd->add_option("-o,--output", args->out, "output BVH (written atomically)")->required();
  cmd->add_option(
      "--speed", args->speed, "walking speed along --path, m/s (default: training mean)");
  cmd->add_option("--fps", args->fps, "output frame rate (default: the model's)");
  cmd->add_option("--tune",
                  args->tune,
                  "NAME=VALUE: override a walk-time tuning value the model recorded, e.g. "
                  "foot_lock.contact_height_m=0.04 (docs/locomotion.md, \"Tuning\"; repeatable)");
  cmd->add_flag("--no-foot-lock",
                args->no_foot_lock,
                "write the raw model output, without the foot-contact cleanup");
  cmd->callback([args] { run_walk(*args); });
}

}  // namespace locoid::cli
