/// @file
/// `locoid eval WALK.h5 BVH... [--contact-height 0.05] [--skate-speed 0.5] [--average-frames 5]`:
/// each held-out capture drives the model with its own pelvis trajectory; prints JSON on stdout
/// (one object for one capture, a list for several) with the joint-angle error, the root-relative
/// position error and the footskate of the model and of the two baselines (mean pose, nearest
/// trial in phase), and the capture's own footskate (metrics/capture_evaluation.hpp).
#pragma once

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "metrics/footskate.hpp"
#include "reference/locomotion/locomotion_model.hpp"

namespace locoid::cli {

/// The arguments of `locoid eval`, one field per flag.
struct EvalArgs {
  std::string model;
  std::vector<std::string> captures;
  metrics::FootskateParams params;
};

/// What `locoid eval` prints: one object per capture, a list for several (or an empty list for
/// none). Throws std::invalid_argument naming the flag for bad footskate parameters.
nlohmann::json evaluate_captures_json(const LocomotionModel& model,
                                      const std::vector<std::string>& captures,
                                      const metrics::FootskateParams& params);

/// Registers `eval` on `app`.
void add_eval_command(CLI::App& app);

}  // namespace locoid::cli
