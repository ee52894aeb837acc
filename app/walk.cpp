#include "app/walk.hpp"

#include <cmath>
#include <filesystem>
#include <stdexcept>
#include <utility>

#include "app/option_values.hpp"
#include "reference/io/bvh.hpp"
#include "reference/io/locomotion_model_file.hpp"
#include "reference/io/path_json.hpp"
#include "reference/locomotion/capture.hpp"
#include "reference/locomotion/model_signals.hpp"
#include "reference/locomotion/speed_law.hpp"
#include "reference/locomotion/tuning.hpp"
#include "reference/skeleton/motion_ops.hpp"

namespace locoid::app {
namespace {

Capture read_capture(const std::string& file) {
  io::BvhFile f = io::read_bvh(file);
  return {file, std::move(f.skeleton), std::move(f.motion)};
}

bool along_path(const WalkRequest& r) { return r.path || !r.path_file.empty(); }

/// The checks of the flags, before anything is read.
void check_walk_request(const WalkRequest& r) {
  if (r.path && !r.path_file.empty())
    throw std::invalid_argument("walk: expected one path, got both a path and --path " +
                                r.path_file);
  if (along_path(r) == !r.pelvis_from.empty())
    throw std::invalid_argument(
        "walk: expected exactly one of --path PATH.json and --pelvis-from CAPTURE.bvh, got " +
        std::string(along_path(r) ? "both" : "neither"));
  const double speed = r.synthesis.speed_m_s;
  require(std::isfinite(speed) && speed >= 0, "--speed", "a speed > 0 m/s", std::to_string(speed));
  require(std::isfinite(r.fps) && r.fps >= 0, "--fps", "a frame rate > 0", std::to_string(r.fps));
  if (!r.pelvis_from.empty() && speed > 0)
    throw std::invalid_argument("walk: --speed applies to --path only (the capture sets its own)");
  if (r.pelvis_from.empty() && !r.pelvis_window.empty())
    throw std::invalid_argument("walk: --pelvis-window applies to --pelvis-from only");
  if (!r.view.empty()) {
    check_view_output(r.view, "--view");
    if (r.output.empty())
      throw std::invalid_argument("walk: --view " + r.view +
                                  " needs the walk written: expected -o WALK.bvh, got none");
  }
  if (!r.pelvis_window.empty() && r.pelvis_window.size() != 2)
    throw std::invalid_argument(
        "walk: --pelvis-window: expected START END (two times in seconds), got " +
        std::to_string(r.pelvis_window.size()) + " values");
}

// The --pelvis-from capture, cut to --pelvis-window when given.
Capture pelvis_capture(const WalkRequest& r) {
  Capture capture = read_capture(r.pelvis_from);
  if (r.pelvis_window.empty()) return capture;
  try {
    capture.motion = time_window(capture.motion, r.pelvis_window[0], r.pelvis_window[1]);
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument("walk: --pelvis-window on " + r.pelvis_from + ": " + e.what());
  }
  return capture;
}

}  // namespace

std::shared_ptr<const LocomotionModel> load_locomotion_model(const LocomotionModelSource& source) {
  if (const auto* file = std::get_if<std::string>(&source))
    return std::make_shared<const LocomotionModel>(io::read_locomotion_model(*file));
  const auto& model = std::get<std::shared_ptr<const LocomotionModel>>(source);
  if (!model)
    throw std::logic_error("app::load_locomotion_model: no locomotion model given (bug in locoid)");
  return model;
}

WalkResult run_walk(const WalkRequest& request) {
  check_walk_request(request);
  WalkResult out;
  out.model = load_locomotion_model(request.model);
  if (!request.tune.empty()) {  // on a copy: the caller's model keeps its recorded values
    auto tuned = std::make_shared<LocomotionModel>(*out.model);
    apply_tuning(tuned->tuning, request.tune, true, "walk");
    out.model = std::move(tuned);
  }
  const LocomotionModel& model = *out.model;
  std::optional<GaitSignals> start_pose;
  if (!request.start_pose.empty())
    start_pose = model_signals(model, read_capture(request.start_pose));
  SynthesisOptions options = request.synthesis;
  options.start_pose = start_pose ? &*start_pose : nullptr;
  if (along_path(request)) {
    const double speed = options.speed_m_s > 0 ? options.speed_m_s : model.mean_speed_m_s;
    SpeedChoice chosen;
    out.motion =
        synthesize_along_path(model,
                              request.path ? *request.path : io::read_path_json(request.path_file),
                              options,
                              &chosen);
    out.speed_note = describe_speed(model, speed, chosen);
  } else {
    const PelvisDrive drive = pelvis_drive(model, pelvis_capture(request));
    out.motion = synthesize_from_pelvis(model, drive, options);
    out.pelvis_scale = drive.scale;
  }
  // --pelvis-from uses no zig-zag model.
  out.initial = !request.start_pose.empty() ? "eq. (16) on " + request.start_pose
                : !along_path(request)
                    ? "zero, warmed up on two strides"
                    : "zero, warmed up on one stride (zig-zag: nearest training trial)";
  if (request.fps > 0) out.motion = resample(model.skeleton, out.motion, 1.0 / request.fps);
  if (!request.output.empty()) io::write_bvh_file(request.output, model.skeleton, out.motion);
  if (!request.view.empty()) {
    // The trial names are the capture files as learn was given them, one trial per walking part
    // (walking_part.hpp): a capture's parts are consecutive trials of its name.
    ViewRequest view{.walk = request.output, .captures = {}, .output = request.view};
    for (std::size_t j = 0; j < model.trials.size(); ++j) {
      const TrainingTrial& trial = model.trials[j];
      if (j > 0 && model.trials[j - 1].name == trial.name) continue;
      std::error_code error;
      (std::filesystem::is_regular_file(trial.name, error) ? view.captures : out.view_missing)
          .push_back(trial.name);
    }
    out.view = run_view(view);
  }
  return out;
}

}  // namespace locoid::app
