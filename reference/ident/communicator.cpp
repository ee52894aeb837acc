#include "reference/ident/communicator.hpp"

#include <algorithm>
#include <limits>
#include <stdexcept>
#include <string>

#include "reference/ident/detail/lapack.hpp"

namespace locoid {

void SerialCommunicator::send(int to, std::span<const double>) {
  throw std::logic_error("SerialCommunicator: send to rank " + std::to_string(to) +
                         " with one process (bug in locoid)");
}

void SerialCommunicator::receive(int from, std::span<double>) {
  throw std::logic_error("SerialCommunicator: receive from rank " + std::to_string(from) +
                         " with one process (bug in locoid)");
}

namespace {

std::span<double> entries(Eigen::MatrixXd& values) {
  return {values.data(), static_cast<std::size_t>(values.size())};
}

}  // namespace

void reduce_sum(Communicator& comm, Eigen::MatrixXd& values) { comm.reduce_sum(entries(values)); }

void all_sum(Communicator& comm, Eigen::MatrixXd& values) {
  comm.reduce_sum(entries(values));
  comm.broadcast(entries(values));
}

void broadcast(Communicator& comm, Eigen::MatrixXd& values) {
  double shape[2] = {static_cast<double>(values.rows()), static_cast<double>(values.cols())};
  comm.broadcast(shape);
  values.resize(static_cast<Eigen::Index>(shape[0]), static_cast<Eigen::Index>(shape[1]));
  comm.broadcast(entries(values));
}

void combine_triangular(Communicator& comm, Eigen::MatrixXd& R) {
  const int rank = comm.rank(), ranks = comm.size();
  Eigen::MatrixXd other(R.rows(), R.cols());
  // Level k pairs rank i (a multiple of 2^(k+1)) with i + 2^k, which sends its factor and is
  // done: after ceil(log2 P) levels rank 0 holds the factor of all. Each merge is the QR of two
  // stacked triangles, [R_i; R_j] = Q R (dtpqrt with l = r), so R^T R = R_i^T R_i + R_j^T R_j.
  for (int step = 1; step < ranks; step *= 2) {
    if (rank % (2 * step) == step) {
      comm.send(rank - step, entries(R));
      return;
    }
    if (rank % (2 * step) == 0 && rank + step < ranks) {
      comm.receive(rank + step, entries(other));
      if (!R.allFinite() || !other.allFinite()) {
        // An overflowed regression stays overflowed (QrAccumulator's rule), not LAPACK on NaN.
        R.setConstant(std::numeric_limits<double>::quiet_NaN());
        continue;
      }
      detail::fold_rows(R, other, R.rows());
    }
  }
}

void share(Communicator& comm, int owner, std::vector<double>& values) {
  double length = static_cast<double>(values.size());
  if (owner != 0) {
    if (comm.rank() == owner) {
      comm.send(0, {&length, 1});
      comm.send(0, values);
    } else if (comm.root()) {
      comm.receive(owner, {&length, 1});
      values.resize(static_cast<std::size_t>(length));
      comm.receive(owner, values);
    }
  }
  comm.broadcast({&length, 1});
  values.resize(static_cast<std::size_t>(length));
  comm.broadcast(values);
}

std::vector<int> balanced_owners(std::span<const double> costs, int ranks) {
  std::vector<std::size_t> order(costs.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    return costs[a] > costs[b];
  });
  std::vector<double> load(static_cast<std::size_t>(ranks), 0.0);
  std::vector<int> owner(costs.size(), 0);
  for (const std::size_t i : order) {
    const auto least = std::min_element(load.begin(), load.end());
    owner[i] = static_cast<int>(least - load.begin());
    *least += costs[i];
  }
  return owner;
}

std::vector<std::size_t> owned_experiments(const SampleSource& source, int rank, int ranks) {
  double total = 0;
  for (std::size_t j = 0; j < source.experiments(); ++j)
    total += static_cast<double>(source.samples(j));
  std::vector<std::size_t> out;
  double start = 0;
  for (std::size_t j = 0; j < source.experiments(); ++j) {
    const double middle = start + 0.5 * static_cast<double>(source.samples(j));
    const int owner = std::min(ranks - 1, static_cast<int>(middle / total * ranks));
    if (owner == rank) out.push_back(j);
    start += static_cast<double>(source.samples(j));
  }
  return out;
}

}  // namespace locoid
