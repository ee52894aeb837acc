/// @file
/// The processes one identification runs on (docs/scale.md, "Beyond one machine"). identify()
/// only ever needs four collective steps from them, so the identification core stays free of
/// MPI: an element-wise sum onto rank 0, a broadcast from rank 0, and a send and a receive for
/// the TSQR tree that merges triangular factors. SerialCommunicator is the one-process case;
/// reference/mpi's MpiCommunicator runs the same code under `mpirun`.
///
/// What is split: the Hankel windows (the correlations of gram, the folds of stream) are split
/// by window count, so the chunks of a long experiment go to different ranks; the stages that
/// carry a recursion along a record (B/D/x0, the fit check, the means) take whole experiments.
/// Every rank reads only the samples of its share.
#pragma once

#include <Eigen/Core>
#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include "reference/ident/sample_source.hpp"

namespace locoid {

/// Rank 0 .. size() - 1 of a group of processes that all call the same collective steps in the
/// same order. The values of a step must have the same length on every rank.
class Communicator {
 public:
  virtual ~Communicator() = default;
  virtual int rank() const = 0;
  virtual int size() const = 0;
  bool root() const { return rank() == 0; }
  /// Rank 0's values become the element-wise sum over all ranks; the other ranks' values are
  /// left unspecified.
  virtual void reduce_sum(std::span<double> values) = 0;
  /// Every rank's values become rank 0's.
  virtual void broadcast(std::span<double> values) = 0;
  /// Point-to-point, for the reduction tree of combine_triangular.
  virtual void send(int to, std::span<const double> values) = 0;
  virtual void receive(int from, std::span<double> values) = 0;
  /// Bytes of values this rank has handed to the others so far: its addends of reduce_sum (not
  /// rank 0's), rank 0's broadcast values, and sends.
  virtual std::uint64_t bytes_sent() const = 0;
};

/// One process: the sum and the broadcast leave the values as they are.
class SerialCommunicator final : public Communicator {
 public:
  int rank() const override { return 0; }
  int size() const override { return 1; }
  void reduce_sum(std::span<double>) override {}
  void broadcast(std::span<double>) override {}
  /// A single process has no one to talk to: these throw std::logic_error (a bug in locoid).
  void send(int to, std::span<const double> values) override;
  void receive(int from, std::span<double> values) override;
  std::uint64_t bytes_sent() const override { return 0; }
};

/// reduce_sum of a whole matrix (same shape on every rank).
void reduce_sum(Communicator& comm, Eigen::MatrixXd& values);
/// The element-wise sum on every rank (reduce_sum, then broadcast, so all ranks hold the same
/// bits).
void all_sum(Communicator& comm, Eigen::MatrixXd& values);
/// Rank 0's matrix, shape included, on every rank.
void broadcast(Communicator& comm, Eigen::MatrixXd& values);
/// The TSQR merge: with R_k the r x r upper-triangular factor of rank k, rank 0's R becomes the
/// upper-triangular factor of [R_0; R_1; ...; R_{P-1}] (R^T R = sum_k R_k^T R_k), by a binary
/// tree of log2(P) levels, each a dtpqrt of two stacked triangles. Not sign normalized. A
/// non-finite factor makes the result NaN. The other ranks' R are left unspecified.
void combine_triangular(Communicator& comm, Eigen::MatrixXd& R);

/// `owner`'s values, of a length only it knows, on every rank (the other ranks' values are
/// replaced): a send to rank 0 unless it is rank 0, then a broadcast of the length and the values.
/// For results of different sizes made on different ranks (`locoid learn`'s sub-models).
void share(Communicator& comm, int owner, std::vector<double>& values);

/// Independent jobs of the given costs split between `ranks` (longest processing time first:
/// the costliest job goes to the rank with the least cost so far, ties to the lowest rank);
/// owner[i] is job i's rank. The same on every rank: it depends on the costs only.
std::vector<int> balanced_owners(std::span<const double> costs, int ranks);

/// The experiments rank `rank` of `ranks` takes whole (B/D, x0, the fit check, the means):
/// experiment j goes to the rank whose equal share of all samples holds j's middle sample, so
/// they are the experiments its windows mostly cover too. Rank 0 of 1 takes all, in order.
std::vector<std::size_t> owned_experiments(const SampleSource& source, int rank, int ranks);

}  // namespace locoid
