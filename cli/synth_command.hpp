/// @file
/// `locoid synth lti`: a random ground-truth system and its experiments, written as a dataset file
/// (DESIGN.md section 4) with /truth, the generator's settings as truth attributes, and each
/// experiment's true x0. `locoid synth walk`: procedural walking trials as BVH, each with the
/// ground truth it was made from in a JSON sidecar OUT.truth.json (docs/locomotion_data.md).
/// Both are app/synth.hpp.
#pragma once

#include <CLI/CLI.hpp>

namespace locoid::cli {

/// Registers `synth` (with its `lti` and `walk` subcommands) on `app`.
void add_synth_command(CLI::App& app);

}  // namespace locoid::cli
