/// @file
/// identify()'s Communicator (reference/ident/communicator.hpp) over MPI_COMM_WORLD: what
/// `mpirun -np P locoid identify` runs on (docs/scale.md, "Beyond one machine"). Built only when
/// CMake finds MPI (option LOCOID_MPI); this header does not include mpi.h.
#pragma once

#include <cstdint>
#include <span>

#include "reference/ident/communicator.hpp"

namespace locoid::mpi {

/// Initializes MPI at construction and finalizes it at destruction: at most one per process,
/// created and used on the main thread (identify()'s worker threads never call MPI, so
/// MPI_THREAD_FUNNELED is asked for). MPI errors abort the job (MPI's default error handler).
class MpiCommunicator final : public Communicator {
 public:
  MpiCommunicator();
  ~MpiCommunicator() override;
  MpiCommunicator(const MpiCommunicator&) = delete;
  MpiCommunicator& operator=(const MpiCommunicator&) = delete;

  int rank() const override { return rank_; }
  int size() const override { return size_; }
  void reduce_sum(std::span<double> values) override;  ///< MPI_Reduce (MPI_SUM) onto rank 0
  void broadcast(std::span<double> values) override;   ///< MPI_Bcast from rank 0
  void send(int to, std::span<const double> values) override;
  void receive(int from, std::span<double> values) override;
  /// Counted as the values this rank passes to MPI (8 bytes a double); what Open MPI's own
  /// reduction and broadcast trees forward on behalf of other ranks is not included.
  std::uint64_t bytes_sent() const override { return bytes_sent_; }

  /// Ends every rank of the job with `code` (MPI_Abort): a rank that failed alone must not leave
  /// the others waiting in a collective step.
  [[noreturn]] void abort(int code) const;

 private:
  int rank_ = 0, size_ = 1;
  std::uint64_t bytes_sent_ = 0;
};

}  // namespace locoid::mpi
