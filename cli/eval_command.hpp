/// @file
/// `locoid eval WALK.h5 BVH... [--contact-height 0.05] [--skate-speed 0.5] [--average-frames 5]`:
/// each held-out capture drives the model with its own pelvis trajectory (app/eval.hpp); prints
/// JSON on stdout (one object for one capture, a list for several) with the joint-angle error,
/// the root-relative position error and the footskate of the model and of the two baselines
/// (mean pose, nearest trial in phase), and the capture's own footskate.
#pragma once

#include <CLI/CLI.hpp>

namespace locoid::cli {

/// Registers `eval` on `app`.
void add_eval_command(CLI::App& app);

}  // namespace locoid::cli
