/// @file
/// `locoid learn BVH... -o WALK.h5 [--orders 10,10,15,15,10,10,10] [--block-rows 0,...]
/// [--fps F] [--state-memory 0.15]`: the whole locomotion model from motion captures
/// (reference/locomotion/learn.hpp), written as one HDF5 locomotion-model file.
#pragma once

#include <CLI/CLI.hpp>
#include <string>
#include <vector>

#include "reference/ident/communicator.hpp"
#include "reference/locomotion/locomotion_model.hpp"

namespace locoid::cli {

/// The options of `locoid learn`, one field per flag (also filled by the Python package).
struct LearnArgs {
  std::vector<std::string> captures;
  std::string out;
  std::string orders = "10,10,15,15,10,10,10";
  std::string block_rows = "0";
  double fps = 30;  // 1 / kModelFrameTimeS; 0 keeps the captures' own rate
  double state_memory_s = GaitTuning{}.state_memory_s;
  std::vector<std::string> tune;  // NAME=VALUE tuning values (tuning.hpp), applied in order
};

/// The locomotion model `locoid learn` writes, from the captures' files. Throws
/// std::invalid_argument naming the flag for a bad value, io::FileError for a bad capture.
LocomotionModel learn_from_files(const LearnArgs& a);
/// The same on the ranks of `comm` (reference/locomotion/learn.hpp): every rank returns it.
LocomotionModel learn_from_files(const LearnArgs& a, Communicator& comm);

/// Registers `learn` on `app`.
void add_learn_command(CLI::App& app);

}  // namespace locoid::cli
