/// @file
/// `locoid learn BVH... -o WALK.h5 [--orders 10,10,15,15,10,10,10] [--block-rows 0,...]
/// [--fps F] [--state-memory 0.15]`: the whole locomotion model from motion captures
/// (app/learn.hpp), written as one HDF5 locomotion-model file.
#pragma once

#include <CLI/CLI.hpp>

namespace locoid::cli {

/// Registers `learn` on `app`.
void add_learn_command(CLI::App& app);

}  // namespace locoid::cli
