/// @file
/// `locoid walk WALK.h5 --path PATH.json -o OUT.bvh [--speed V] [--fps F] [--start-pose BVH]`
/// and `locoid walk WALK.h5 --pelvis-from CAPTURE.bvh -o OUT.bvh`: synthesis with a learned
/// locomotion model (app/walk.hpp), written as BVH on the learned skeleton.
#pragma once

#include <CLI/CLI.hpp>

namespace locoid::cli {

/// Registers `walk` on `app`.
void add_walk_command(CLI::App& app);

}  // namespace locoid::cli
