/// @file
/// `locoid eval WALK.h5 BVH... [--contact-height 0.05] [--skate-speed 0.5] [--average-frames 5]`:
/// each held-out capture drives the model with its own pelvis trajectory; prints JSON on stdout
/// (one object for one capture, a list for several) with the joint-angle error, the root-relative
/// position error and the footskate of the model and of the two baselines (mean pose, nearest
/// trial in phase), and the capture's own footskate.
#pragma once

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>
#include <string>

#include "metrics/footskate.hpp"
#include "reference/locomotion/learn.hpp"

namespace locoid::cli {

/// The evaluation of one capture (the JSON object `locoid eval` prints for it). The model starts
/// from the default initial states (the training trial nearest the capture's speed): no frame of
/// the capture's joint angles is given to the model or to the baselines.
nlohmann::json evaluate_capture(const LocomotionModel& model,
                                const Capture& capture,
                                const metrics::FootskateParams& params);

/// Registers `eval` on `app`.
void add_eval_command(CLI::App& app);

}  // namespace locoid::cli
