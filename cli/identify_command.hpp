/// @file
/// `locoid identify DATASET -o MODEL`: one reference identification, written as a model file
/// (DESIGN.md section 4) with the run's report as attributes on /model.
///
/// Outcome policy: when identify() reports a status other than success (the data are not
/// persistently exciting, or a least-squares step is ill-conditioned) the model is still written
/// (its `status` and `message` attributes say why) and one `locoid: warning: ...` line goes to
/// stderr; the exit code is 0. A model holding NaN or Inf is never written: that is an error
/// (exit code 1, no output file).
///
/// Under `mpirun -np P` (Open MPI, in a build with LOCOID_MPI) the P processes split the work
/// (identify()'s Communicator overload, docs/scale.md); rank 0 writes the model, the others write
/// nothing. A failure on any rank prints its error and ends the whole job (MPI_Abort, code 1).
#pragma once

#include <CLI/CLI.hpp>
#include <string>

#include "reference/ident/identify.hpp"

namespace locoid::cli {

/// The options of `locoid identify` as given on the command line (strings where the flag takes a
/// spelling or "auto"). The Python package (python/) fills the same struct from keyword arguments,
/// so both check and spell them alike.
struct IdentifyCommandOptions {
  std::string dataset, output;
  std::string order = "auto", block_rows = "auto";
  std::string order_rule = "noise-floor", bd = "ls", x0 = "ls", rfactor = "auto";
  std::string stability = "auto";
  double stability_margin = 1e-3;
  int threads = 1;
  Eigen::Index chunk_samples = kDefaultChunkSamples;
  bool no_feedthrough = false, remove_mean = false;
  /// One line per rank on stderr: samples read, bytes sent to the other ranks, wall and CPU time.
  bool verbose = false;
};

/// The identify options those flags ask for. Throws std::invalid_argument naming the flag, what
/// was expected and what was given.
IdentifyOptions to_identify_options(const IdentifyCommandOptions& o);

/// Registers `identify` on `app`.
void add_identify_command(CLI::App& app);

}  // namespace locoid::cli
