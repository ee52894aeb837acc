#include "cli/mpi_launch.hpp"

#include <cstdlib>
#include <exception>
#include <iostream>
#include <stdexcept>

#ifdef LOCOID_HAVE_MPI
#include "reference/mpi/mpi_communicator.hpp"
#endif

namespace locoid::cli {

int launched_ranks() {
  const char* size = std::getenv("OMPI_COMM_WORLD_SIZE");
  if (size == nullptr) return 1;
  char* end = nullptr;
  const long ranks = std::strtol(size, &end, 10);
  if (end == size || *end != '\0' || ranks < 1 || ranks > 1 << 24)
    throw std::invalid_argument(std::string("OMPI_COMM_WORLD_SIZE: expected a positive integer "
                                            "(set by mpirun), got '") +
                                size + "' (hint: run locoid under mpirun or without it)");
  return static_cast<int>(ranks);
}

// `command` names the command only in a build without MPI.
void run_on_ranks([[maybe_unused]] const std::string& command,
                  const std::function<void(Communicator&)>& body) {
  if (launched_ranks() > 1) {
#ifdef LOCOID_HAVE_MPI
    mpi::MpiCommunicator comm;
    try {
      body(comm);
    } catch (const std::exception& e) {
      std::cerr << "locoid: error: rank " << comm.rank() << " of " << comm.size() << ": "
                << e.what() << '\n';
      comm.abort(1);
    }
    return;
#else
    throw std::invalid_argument(command + ": started by mpirun -np " +
                                std::to_string(launched_ranks()) +
                                ", but this locoid was built without MPI (hint: install "
                                "libopenmpi-dev and configure with -DLOCOID_MPI=ON, or run one "
                                "process)");
#endif
  }
  SerialCommunicator one;
  body(one);
}

}  // namespace locoid::cli
