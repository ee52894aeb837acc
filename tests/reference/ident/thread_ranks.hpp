/// @file
/// Ranks of a Communicator (reference/ident/communicator.hpp) simulated by threads of one process
/// exchanging messages, so that the code split between ranks is tested without MPI
/// (communicator_test.cpp, the locomotion learning's split between ranks). tests/mpi runs the
/// same code under mpirun.
#pragma once

#include <algorithm>
#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <deque>
#include <exception>
#include <map>
#include <mutex>
#include <span>
#include <stdexcept>
#include <string>
#include <thread>
#include <utility>
#include <vector>

#include "reference/ident/communicator.hpp"

namespace locoid::testing {

// FIFO queues of messages between each ordered pair of ranks. A wait longer than a minute means
// the ranks called their collective steps out of order (a deadlock): it throws instead of hanging.
class Mailboxes {
 public:
  void post(int from, int to, std::vector<double> values) {
    const std::lock_guard<std::mutex> lock(mutex_);
    queues_[{from, to}].push_back(std::move(values));
    ready_.notify_all();
  }
  std::vector<double> take(int from, int to) {
    std::unique_lock<std::mutex> lock(mutex_);
    std::deque<std::vector<double>>& queue = queues_[{from, to}];
    if (!ready_.wait_for(lock, std::chrono::minutes(1), [&] { return !queue.empty(); }))
      throw std::runtime_error("rank " + std::to_string(to) + " waited a minute for rank " +
                               std::to_string(from) + ": collective steps out of order");
    std::vector<double> values = std::move(queue.front());
    queue.pop_front();
    return values;
  }

 private:
  std::mutex mutex_;
  std::condition_variable ready_;
  std::map<std::pair<int, int>, std::deque<std::vector<double>>> queues_;
};

// One rank of P threads; the sum and the broadcast are made of sends, as a naive MPI would.
class ThreadRank final : public Communicator {
 public:
  ThreadRank(Mailboxes& mail, int rank, int size) : mail_(mail), rank_(rank), size_(size) {}
  int rank() const override { return rank_; }
  int size() const override { return size_; }
  void reduce_sum(std::span<double> values) override {
    if (rank_ != 0) return send(0, values);
    for (int k = 1; k < size_; ++k) {
      const std::vector<double> addend = mail_.take(k, 0);
      for (std::size_t i = 0; i < values.size(); ++i) values[i] += addend.at(i);
    }
  }
  void broadcast(std::span<double> values) override {
    if (rank_ != 0) return receive(0, values);
    for (int k = 1; k < size_; ++k) send(k, values);
  }
  void send(int to, std::span<const double> values) override {
    mail_.post(rank_, to, {values.begin(), values.end()});
    bytes_ += values.size() * sizeof(double);
  }
  void receive(int from, std::span<double> values) override {
    const std::vector<double> got = mail_.take(from, rank_);
    if (got.size() != values.size())
      throw std::logic_error("rank " + std::to_string(rank_) + " expected " +
                             std::to_string(values.size()) + " values from rank " +
                             std::to_string(from) + ", got " + std::to_string(got.size()));
    std::copy(got.begin(), got.end(), values.begin());
  }
  std::uint64_t bytes_sent() const override { return bytes_; }

 private:
  Mailboxes& mail_;
  int rank_, size_;
  std::uint64_t bytes_ = 0;
};

// body(comm, rank) on `ranks` threads, one rank each; what each returned, in rank order. The
// first exception of a rank is rethrown after all have finished.
template <typename Result, typename Body>
std::vector<Result> on_ranks(int ranks, const Body& body) {
  Mailboxes mail;
  std::vector<Result> out(static_cast<std::size_t>(ranks));
  std::vector<std::exception_ptr> errors(out.size());
  std::vector<std::thread> threads;
  for (int k = 0; k < ranks; ++k)
    threads.emplace_back([&, k] {
      const auto i = static_cast<std::size_t>(k);
      try {
        ThreadRank comm(mail, k, ranks);
        out[i] = body(comm);
      } catch (...) {
        errors[i] = std::current_exception();
      }
    });
  for (std::thread& t : threads) t.join();
  for (const std::exception_ptr& e : errors)
    if (e) std::rethrow_exception(e);
  return out;
}

}  // namespace locoid::testing
