/// @file
/// `eval`: each held-out capture drives the model with its own pelvis trajectory, scored against
/// the capture beside two baselines (mean pose, nearest trial in phase) and the capture's own
/// footskate and gait (metrics/capture_evaluation.hpp). What `locoid eval` (cli/) prints and
/// locoid.eval (python/) returns.
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "app/walk.hpp"
#include "metrics/capture_evaluation.hpp"
#include "metrics/footskate.hpp"

namespace locoid::app {

struct EvalRequest {
  LocomotionModelSource model = {};
  std::vector<std::string> captures = {};  ///< BVH files on the learned skeleton
  metrics::FootskateParams params = {};
};

struct EvalResult {
  std::vector<metrics::CaptureEvaluation> evaluations = {};  ///< one per capture, in order

  /// What `locoid eval` prints: one object per capture (README, "locoid eval"; NaN figures as
  /// null), a list for several (or an empty list for none).
  nlohmann::json to_json() const;
};

/// Checks the footskate parameters (std::invalid_argument naming --contact-height, --skate-speed
/// or --average-frames) before reading anything, then reads the model and each capture and
/// evaluates it. Throws std::invalid_argument for a capture that does not fit the model,
/// io::FileError for a bad file.
EvalResult run_eval(const EvalRequest& request);

}  // namespace locoid::app
