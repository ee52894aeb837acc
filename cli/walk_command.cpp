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
#include "reference/locomotion/foot_lock.hpp"
#include "reference/locomotion/learn.hpp"
#include "reference/locomotion/path_walk.hpp"
#include "reference/locomotion/synthesis.hpp"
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
}

}  // namespace

WalkResult synthesize_walk(const LocomotionModel& model,
                           const WalkArgs& a,
                           const std::optional<Path>& given_path) {
  const bool along_path = given_path || !a.path.empty();
  check_walk_args(a, along_path);
  // Default initial states: zero (the operating point) for PS and S1..S5; the zig-zag
  // oscillator of the preprocessing model starts from the training trial nearest in speed
  // (from zero it would stay at zero).
  InitialStates x0 = zero_initial_states(model);
  if (!a.start_pose.empty())
    x0 = start_pose_initial_states(model, model_signals(model, read_capture(a.start_pose)));
  // Zero states are warmed up on one stride of the reflected start; eq. (16) states are for frame
  // 0.
  const Eigen::Index warmup = a.start_pose.empty() ? stride_frames(model) : 0;
  Walk walk;
  if (along_path) {
    const Path path = given_path ? *given_path : io::read_path_json(a.path);
    const double speed = a.speed > 0 ? a.speed : model.mean_speed_m_s;
    const SmoothPath smooth =
        sample_path_walk(path, speed, model.frame_time_s, model.pelvis_height_m);
    const auto pre = static_cast<std::size_t>(SubModelId::kPreprocessing);
    if (a.start_pose.empty()) x0.x0[pre] = nearest_trial_initial_states(model, speed).x0[pre];
    walk = walk_along_smooth_path(model, smooth.points, smooth.heading_rad, x0, warmup);
    check_walk(model, walk, &smooth.points);
  } else {
    const GaitSignals g = model_signals(model, read_capture(a.pelvis_from));
    walk = walk_from_pelvis(model, g.pelvis_position, g.path.heading_rad, x0, warmup);
    check_walk(model, walk, nullptr);
  }
  // --pelvis-from uses no zig-zag model.
  const std::string initial =
      !a.start_pose.empty() ? "eq. (16) on " + a.start_pose
      : !along_path         ? "zero, warmed up on one stride"
                            : "zero, warmed up on one stride (zig-zag: nearest training trial)";
  if (!a.no_foot_lock) {
    walk = foot_lock(model, walk);
    check_walk(model, walk, nullptr);
  }
  Motion motion = walk_motion(model, walk);
  if (a.fps > 0) motion = resample(model.skeleton, motion, 1.0 / a.fps);
  return {std::move(motion), initial};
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
            << result.initial << ")\n";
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
                  "BVH capture whose pelvis trajectory drives the model (no preprocessing)");
  cmd->add_option("--start-pose",
                  args->start_pose,
                  "BVH clip on the learned skeleton: initial states by eq. (16) from its first "
                  "frames (default: the training trial nearest in speed)");
  cmd->add_option("-o,--output", args->out, "output BVH (written atomically)")->required();
  cmd->add_option(
      "--speed", args->speed, "walking speed along --path, m/s (default: training mean)");
  cmd->add_option("--fps", args->fps, "output frame rate (default: the model's)");
  cmd->add_flag("--no-foot-lock",
                args->no_foot_lock,
                "write the raw model output, without the foot-contact cleanup");
  cmd->callback([args] { run_walk(*args); });
}

}  // namespace locoid::cli
