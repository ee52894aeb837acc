/// @file
/// How a command learns that `mpirun` started it as one of several processes, and runs its work
/// on them (docs/scale.md, "Beyond one machine"). `identify` and `learn` split their work
/// between the ranks.
#pragma once

#include <functional>
#include <string>

#include "reference/ident/communicator.hpp"

namespace locoid::cli {

/// The processes Open MPI's mpirun started this job with (its OMPI_COMM_WORLD_SIZE), 1 when the
/// command was not started by mpirun. Throws std::invalid_argument on a value that is no
/// positive integer.
int launched_ranks();

/// body(comm) on the ranks mpirun started (MpiCommunicator over MPI_COMM_WORLD), or on one
/// process (SerialCommunicator) without mpirun or with -np 1. On several ranks an exception
/// prints "locoid: error: rank k of P: ..." and ends the whole job (MPI_Abort, exit code 1), so
/// that no rank waits for one that is gone. In a build without MPI, several ranks throw
/// std::invalid_argument (`command` names the command in the message) instead of running P times
/// over.
void run_on_ranks(const std::string& command, const std::function<void(Communicator&)>& body);

}  // namespace locoid::cli
