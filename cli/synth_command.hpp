/// @file
/// `locoid synth lti`: a random ground-truth system and its experiments, written as a dataset file
/// (DESIGN.md section 4) with /truth, the generator's settings as truth attributes, and each
/// experiment's true x0.
/// `locoid synth walk`: procedural walking trials (synthetic/walker.hpp) as BVH, each with the
/// ground truth it was made from (parameters, path, phase, contacts, root path) in a JSON sidecar
/// OUT.truth.json (docs/locomotion_data.md).
#pragma once

#include <CLI/CLI.hpp>
#include <cstdint>
#include <limits>
#include <string>

#include "reference/io/hdf5_files.hpp"

namespace locoid::cli {

/// The options of `locoid synth lti`, one field per flag (also filled by the Python package).
struct SynthLtiOptions {
  Eigen::Index states = 4, inputs = 2, outputs = 3, experiments = 3;
  Eigen::Index samples = 400, samples_max = 0;  // 0: same as samples
  double pole_radius = 0.95, min_pole_radius = 0.3;
  double snr_db = std::numeric_limits<double>::infinity();
  bool no_feedthrough = false;
  std::uint64_t seed = 1;
  std::string input = "white";
  int gzip_level = 0;  // 0: u and y not compressed
  std::string output;
};

/// The dataset `locoid synth lti` writes: the random system as /truth with the settings as truth
/// attributes, the experiments and each one's true x0. Throws std::invalid_argument naming the flag
/// when a value is out of range.
io::DatasetFile synth_lti_dataset(const SynthLtiOptions& o);

/// Registers `synth` (with its `lti` and `walk` subcommands) on `app`.
void add_synth_command(CLI::App& app);

}  // namespace locoid::cli
