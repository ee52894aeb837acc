#include "reference/mpi/mpi_communicator.hpp"

#include <mpi.h>

#include <algorithm>
#include <climits>
#include <cstddef>
#include <cstdlib>

namespace locoid::mpi {
namespace {

// MPI counts are int: longer buffers go in pieces of at most this many doubles.
constexpr std::size_t kMaxCount = INT_MAX / 2;

template <typename Call>
void in_pieces(std::size_t count, const Call& call) {
  for (std::size_t first = 0; first < count; first += kMaxCount)
    call(first, static_cast<int>(std::min(kMaxCount, count - first)));
}

}  // namespace

MpiCommunicator::MpiCommunicator() {
  int provided = 0;
  MPI_Init_thread(nullptr, nullptr, MPI_THREAD_FUNNELED, &provided);
  MPI_Comm_rank(MPI_COMM_WORLD, &rank_);
  MPI_Comm_size(MPI_COMM_WORLD, &size_);
}

MpiCommunicator::~MpiCommunicator() { MPI_Finalize(); }

void MpiCommunicator::reduce_sum(std::span<double> values) {
  in_pieces(values.size(), [&](std::size_t first, int count) {
    double* data = values.data() + first;
    // Rank 0 adds into its own buffer; the others' buffers are only read.
    MPI_Reduce(
        rank_ == 0 ? MPI_IN_PLACE : data, data, count, MPI_DOUBLE, MPI_SUM, 0, MPI_COMM_WORLD);
  });
  if (rank_ != 0) bytes_sent_ += values.size() * sizeof(double);
}

void MpiCommunicator::broadcast(std::span<double> values) {
  in_pieces(values.size(), [&](std::size_t first, int count) {
    MPI_Bcast(values.data() + first, count, MPI_DOUBLE, 0, MPI_COMM_WORLD);
  });
  if (rank_ == 0 && size_ > 1) bytes_sent_ += values.size() * sizeof(double);
}

void MpiCommunicator::send(int to, std::span<const double> values) {
  in_pieces(values.size(), [&](std::size_t first, int count) {
    MPI_Send(values.data() + first, count, MPI_DOUBLE, to, 0, MPI_COMM_WORLD);
  });
  bytes_sent_ += values.size() * sizeof(double);
}

void MpiCommunicator::receive(int from, std::span<double> values) {
  in_pieces(values.size(), [&](std::size_t first, int count) {
    MPI_Recv(values.data() + first, count, MPI_DOUBLE, from, 0, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
  });
}

void MpiCommunicator::abort(int code) const {
  MPI_Abort(MPI_COMM_WORLD, code);
  std::abort();  // MPI_Abort does not return; this tells the compiler so
}

}  // namespace locoid::mpi
