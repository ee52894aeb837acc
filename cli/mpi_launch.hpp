/// @file
/// How a command learns that `mpirun` started it as one of several processes (docs/scale.md,
/// "Beyond one machine"). Only `identify` splits its work between ranks; the others refuse to
/// run P times over.
#pragma once

#include <string>

namespace locoid::cli {

/// The processes Open MPI's mpirun started this job with (its OMPI_COMM_WORLD_SIZE), 1 when the
/// command was not started by mpirun. Throws std::invalid_argument on a value that is no
/// positive integer.
int launched_ranks();

/// Throws std::invalid_argument when launched_ranks() > 1: `command` does not split its work
/// between ranks, and P copies of it would each do all of it and write the same output.
void require_one_process(const std::string& command);

}  // namespace locoid::cli
