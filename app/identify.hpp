/// @file
/// `identify`: one reference identification (reference/ident/identify.hpp) from a dataset file or
/// experiments in memory, as the model file (DESIGN.md section 4) holds it, written atomically when
/// asked. What `locoid identify` (cli/) and locoid.identify (python/) both run.
#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <variant>
#include <vector>

#include "reference/ident/communicator.hpp"
#include "reference/ident/identify.hpp"
#include "reference/io/hdf5_files.hpp"

namespace locoid::app {

struct IdentifyRequest {
  /// A dataset file (read chunk by chunk: memory does not grow with N) or experiments in memory.
  std::variant<std::string, std::vector<Experiment>> dataset = {};
  IdentifyOptions options = {};
  std::string output = {};  ///< the model file to write; empty: none is written
  /// Gather per rank the samples read, bytes sent, wall and CPU time (`--verbose`).
  bool measure_traffic = false;
  /// Called after every read of the dataset file with the samples (time steps) this process has
  /// read so far, every stage's pass over the file counted, and the samples in the file: one
  /// pass. From the reading thread, which may be any of identify's threads. Empty: not called.
  std::function<void(std::uint64_t read, std::uint64_t per_pass)> on_samples_read = {};
};

/// One rank's share of the work (IdentifyRequest::measure_traffic).
struct RankTraffic {
  std::uint64_t bytes_read = 0;  ///< bytes of samples read from the dataset file
  std::uint64_t bytes_sent = 0;  ///< bytes sent to the other ranks
  double wall_s = 0;
  double cpu_s = 0;  ///< this process's CPU time, all threads: how the work was split
};

struct IdentifyResult {
  io::ModelFile model = {};  ///< what the model file holds (also when nothing was written)
  IdentifyStatus status = IdentifyStatus::kSuccess;
  std::string message = {};  ///< why, when status is not kSuccess
  /// What the user should know of a model that was written (e.g. an unstable estimate
  /// stabilized), one line each (reference IdentifyResult::warnings).
  std::vector<std::string> warnings = {};
  /// One entry per rank on rank 0 when measure_traffic was asked (else empty).
  std::vector<RankTraffic> traffic = {};
};

/// Throws std::invalid_argument naming the flag (--order, --block-rows, --stability-margin,
/// --threads, --chunk-samples), what was expected and what was given, for options that identify
/// cannot run with. run_identify calls it before reading anything.
void check_identify_options(const IdentifyOptions& options);

/// Checks the options, reads the dataset, identifies and writes `output` (when given). A status
/// other than kSuccess is a result, not an error (the model is still written, with its status and
/// message); a model holding NaN or Inf is never written (io::write_model throws). Throws
/// std::invalid_argument for bad options or data, io::FileError for a bad file.
IdentifyResult run_identify(const IdentifyRequest& request);

/// The same on the ranks of `comm` (`mpirun -np P locoid identify`, docs/scale.md): every rank
/// reads its share of the samples; rank 0's result is the model and only rank 0 writes it (the
/// other ranks return an empty result).
IdentifyResult run_identify(const IdentifyRequest& request, Communicator& comm);

}  // namespace locoid::app
