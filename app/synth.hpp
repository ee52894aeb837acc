/// @file
/// `synth lti`: a random ground-truth system and its experiments as a dataset file (DESIGN.md
/// section 4) with /truth, the generator's settings as truth attributes, and each experiment's
/// true x0. `synth walk`: procedural walking trials (synthetic/walker.hpp) as BVH, each with the
/// ground truth it was made from in a JSON sidecar OUT.truth.json (docs/locomotion_data.md).
/// What `locoid synth` (cli/) and locoid.synth.lti (python/) run.
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "reference/io/hdf5_files.hpp"
#include "synthetic/random_system.hpp"
#include "synthetic/walker.hpp"

namespace locoid::app {

struct SynthLtiRequest {
  synthetic::SystemSpec system = {};  ///< n, m, p, the pole radii, feedthrough
  /// K, the sample range, the input kind, the SNR; samples_max 0 takes samples_min (the flags'
  /// default: every experiment of the same length).
  synthetic::ExperimentSpec experiments = {.samples_max = 0};
  std::uint64_t seed = 1;   ///< of the std::mt19937_64 generator
  int gzip_level = 0;       ///< of u and y in the file, 0..9 (0: not compressed)
  std::string output = {};  ///< the dataset file to write; empty: kept in memory
};

struct SynthLtiResult {
  /// The truth with its attributes and each experiment's x0 and samples; when written to
  /// `output`, the truth and its attributes only (the experiments are made and written one at a
  /// time, never all in memory).
  io::DatasetFile dataset = {};
};

/// Checks the request (std::invalid_argument naming the flag: --states, --inputs, --outputs,
/// --experiments, --samples, --samples-max, --pole-radius, --min-pole-radius, --snr, --gzip, and
/// an experiment that would not fit in the available memory), draws the system and its
/// experiments, and writes them (when `output` is given). The same seed gives the same data in
/// memory and in the file.
SynthLtiResult run_synth_lti(const SynthLtiRequest& request);

struct SynthWalkRequest {
  /// The walker's parameters (speed, step length, noise, seed; its frame_time_s is set from
  /// `fps`). An empty path with no path_file: a 5 m line, then a 90 degree left arc of radius 2 m.
  synthetic::WalkerParams walker = {};
  std::string path_file = {};  ///< a path JSON file (io/path_json.hpp) for walker.path
  double fps = 60;             ///< frames per second, in [10, 1000]
  int trials = 0;  ///< > 0: that many random trials (random_walker_params, seed walker.seed)
  /// OUT.bvh (and OUT.truth.json beside it), or with trials a directory for walk_000.bvh ...
  std::string output = {};
};

struct SynthWalkResult {
  std::vector<std::filesystem::path> written = {};  ///< the BVH files, each with its sidecar
};

/// Writes each trial's sidecar, then its BVH (both atomically; if the BVH fails the sidecar is
/// removed). Throws std::invalid_argument naming the flag (--fps, --trials, --path with
/// --trials) and what synthetic::make_walk_trial throws for parameters out of range.
SynthWalkResult run_synth_walk(const SynthWalkRequest& request);

}  // namespace locoid::app
