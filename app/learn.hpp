/// @file
/// `learn`: the whole locomotion model from motion capture files (reference/locomotion/learn.hpp),
/// written as one HDF5 locomotion-model file when asked. What `locoid learn` (cli/) and
/// locoid.learn (python/) run.
#pragma once

#include <array>
#include <cstddef>
#include <functional>
#include <span>
#include <string>
#include <vector>

#include "reference/ident/communicator.hpp"
#include "reference/locomotion/learn.hpp"
#include "reference/locomotion/locomotion_model.hpp"

namespace locoid::app {

struct LearnRequest {
  std::vector<std::string> captures = {};  ///< BVH files on one skeleton
  LearnOptions options = {};
  std::vector<std::string> tune = {};  ///< NAME=VALUE tuning values applied to options.tuning
  std::string output = {};  ///< the locomotion model file to write; empty: none is written
  /// Where learning is, for a progress display: `done` of `total` `unit` ("captures" read, then
  /// "sub-models" identified), `detail` naming what runs now ("" when the stage is done).
  /// Empty: not called.
  std::function<void(
      std::size_t done, std::size_t total, const std::string& unit, const std::string& detail)>
      on_progress = {};
};

struct LearnResult {
  LocomotionModel model = {};
  /// What the user should know about the model (the command prints each as "locoid: warning:
  /// ..."): its own walk's figures out of their bounds against its captures
  /// (metrics::own_walk_disagreement).
  std::vector<std::string> warnings = {};
};

/// The per-sub-model values of `--orders` / `--block-rows` (preprocessing, PS, S1..S5) from a
/// list: kSubModelCount values >= min_value, or one for all. Throws std::invalid_argument naming
/// `option` and the list as given.
std::array<Eigen::Index, kSubModelCount> sub_model_values(std::span<const long long> values,
                                                          const std::string& option,
                                                          Eigen::Index min_value);

/// The same from the flag's text "a,b,c,...".
std::array<Eigen::Index, kSubModelCount> parse_sub_model_values(const std::string& text,
                                                                const std::string& option,
                                                                Eigen::Index min_value);

/// Checks the options (--state-memory), applies `tune` (--tune), reads the captures, learns,
/// checks the model's own walk against its captures (a warning, not an error: the model is still
/// what these captures give) and writes `output` (when given, atomically). Throws
/// std::invalid_argument naming the flag for a bad value or the capture for bad data,
/// io::FileError for a bad capture file.
LearnResult run_learn(const LearnRequest& request);

/// The same on the ranks of `comm` (`mpirun -np P locoid learn`): every rank reads every capture
/// and returns the model; rank 0 writes it.
LearnResult run_learn(const LearnRequest& request, Communicator& comm);

}  // namespace locoid::app
