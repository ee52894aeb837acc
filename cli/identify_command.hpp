/// @file
/// `locoid identify DATASET -o MODEL`: one reference identification (app/identify.hpp), written
/// as a model file (DESIGN.md section 4) with the run's report as attributes on /model.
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

namespace locoid::cli {

/// Registers `identify` on `app`.
void add_identify_command(CLI::App& app);

}  // namespace locoid::cli
