#include "cli/mpi_launch.hpp"

#include <cstdlib>
#include <stdexcept>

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

void require_one_process(const std::string& command) {
  if (const int ranks = launched_ranks(); ranks > 1)
    throw std::invalid_argument("locoid " + command + " runs as one process, got mpirun -np " +
                                std::to_string(ranks) +
                                " (hint: only `locoid identify` splits its work between ranks; "
                                "run this command without mpirun)");
}

}  // namespace locoid::cli
