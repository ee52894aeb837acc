/// @file
/// `locoid walk WALK.h5 --path PATH.json -o OUT.bvh [--speed V] [--fps F] [--start-pose BVH]`
/// and `locoid walk WALK.h5 --pelvis-from CAPTURE.bvh -o OUT.bvh`: synthesis with a learned
/// locomotion model (reference/locomotion/synthesize.hpp), written as BVH on the learned skeleton.
#pragma once

#include <CLI/CLI.hpp>
#include <optional>
#include <string>
#include <vector>

#include "reference/locomotion/locomotion_model.hpp"
#include "reference/locomotion/path.hpp"
#include "reference/skeleton/skeleton.hpp"

namespace locoid::cli {

/// The arguments of `locoid walk`, one field per flag (also filled by the Python package).
struct WalkArgs {
  std::string model, path, pelvis_from, start_pose, out;
  double speed = 0;  // 0: the model's mean training speed
  double fps = 0;    // 0: the model's frame rate
  bool no_foot_lock = false;
  std::vector<double> pelvis_window;  // {START, END} seconds of --pelvis-from; empty: all of it
  std::vector<std::string> tune;      // NAME=VALUE walk-time tuning overrides (tuning.hpp)
};

/// The motion `locoid walk` writes, on the model's skeleton, how its initial states were
/// chosen and, with --pelvis-from, the scale the capture's pelvis trajectory was given (the
/// command's message).
struct WalkResult {
  Motion motion;
  std::string initial;
  double pelvis_scale = 1;
};

/// `locoid walk` without the files: along `path` when given (then a.path is not read), else
/// a.path's file, or driven by the pelvis of a.pelvis_from (exactly one of the two). Throws
/// std::invalid_argument naming the flag for bad values, io::FileError for a bad file.
WalkResult synthesize_walk(const LocomotionModel& model,
                           const WalkArgs& a,
                           const std::optional<Path>& path = std::nullopt);

/// Registers `walk` on `app`.
void add_walk_command(CLI::App& app);

}  // namespace locoid::cli
