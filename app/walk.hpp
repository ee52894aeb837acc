/// @file
/// `walk`: synthesis with a learned locomotion model (reference/locomotion/synthesize.hpp) along a
/// path or driven by a captured pelvis trajectory, as motion on the learned skeleton, written as
/// BVH when asked. What `locoid walk` (cli/) and locoid.WalkModel.walk (python/) run.
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <variant>
#include <vector>

#include "app/view.hpp"
#include "reference/locomotion/locomotion_model.hpp"
#include "reference/locomotion/path.hpp"
#include "reference/locomotion/synthesize.hpp"

namespace locoid::app {

/// A locomotion model file (from `locoid learn`) or a model in memory.
using LocomotionModelSource = std::variant<std::string, std::shared_ptr<const LocomotionModel>>;

/// The model of `source`, read when it is a file.
std::shared_ptr<const LocomotionModel> load_locomotion_model(const LocomotionModelSource& source);

struct WalkRequest {
  LocomotionModelSource model = {};
  /// Along a path: given in memory, or path_file (a path JSON); else driven by the pelvis of
  /// pelvis_from. Exactly one of the three.
  std::optional<Path> path = {};
  std::string path_file = {};
  std::string pelvis_from = {};  ///< a BVH capture of any skeleton, unit and frame rate
  std::vector<double> pelvis_window =
      {};                       ///< {START, END} seconds of pelvis_from; empty: all of it
  std::string start_pose = {};  ///< a BVH clip: initial states by eq. (16); empty: none
  /// Speed along the path (0: the training mean) and the foot lock; its start_pose is set from
  /// the start_pose file.
  SynthesisOptions synthesis = {};
  /// NAME=VALUE walk-time tuning values (docs/locomotion.md, "Tuning") over the model's own.
  std::vector<std::string> tune = {};
  double fps = 0;           ///< the output's frame rate; 0: the model's
  std::string output = {};  ///< the BVH file to write; empty: none is written
  /// An HTML page (app/view.hpp) of `output` beside the model's training captures, those of
  /// its trial names that are files here; empty: none. Needs `output`.
  std::string view = {};
};

struct WalkResult {
  std::shared_ptr<const LocomotionModel> model =
      {};  ///< the model walked (its skeleton is the motion's)
  Motion motion = {};
  std::string initial = {};  ///< how the initial states were chosen (the command's message)
  /// Along a path, how the walk took its speed where it did not simply walk it (describe_speed);
  /// "" where it did.
  std::string speed_note = {};
  double pelvis_scale = 1;  ///< with pelvis_from, the scale the capture's pelvis was given
  ViewResult view = {};     ///< with `view`: the page's files (the walk, then the captures)
  std::vector<std::string> view_missing = {};  ///< training captures not found for the page
};

/// Checks the request (std::invalid_argument naming the flag: exactly one of --path and
/// --pelvis-from, --speed, --fps, --pelvis-window, --view) before reading anything, reads the
/// model and the files, walks and writes `output` (when given, atomically) and the page `view`.
/// Throws std::runtime_error for a walk that diverges or a capture unlike the training's walking,
/// io::FileError for a bad file.
WalkResult run_walk(const WalkRequest& request);

}  // namespace locoid::app
