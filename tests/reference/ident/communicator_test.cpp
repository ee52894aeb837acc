// The ranks of identify() (communicator.hpp) simulated by threads of one process: the TSQR merge,
// the shares of windows and experiments, and identify() on P ranks against one process. The MPI
// build runs the same code under mpirun in tests/mpi.
#include "reference/ident/communicator.hpp"

#include <gtest/gtest.h>

#include <chrono>
#include <condition_variable>
#include <deque>
#include <exception>
#include <limits>
#include <map>
#include <mutex>
#include <ostream>
#include <random>
#include <stdexcept>
#include <string>
#include <thread>
#include <utility>
#include <vector>

#include "metrics/model_scores.hpp"
#include "reference/ident/detail/hankel_gram.hpp"
#include "reference/ident/hankel.hpp"
#include "reference/ident/identify.hpp"
#include "tests/reference/ident/test_systems.hpp"

namespace locoid {
namespace {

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

Eigen::MatrixXd random_upper(std::mt19937_64& rng, Eigen::Index r) {
  std::normal_distribution<double> normal;
  Eigen::MatrixXd R = Eigen::MatrixXd::Zero(r, r);
  for (Eigen::Index j = 0; j < r; ++j)
    for (Eigen::Index i = 0; i <= j; ++i) R(i, j) = normal(rng);
  return R;
}

// The tree merge gives the factor of all ranks' stacked factors: R^T R = sum_k R_k^T R_k, upper
// triangular, for every P (powers of two and not); each rank but 0 sends its r x r factor once.
TEST(CombineTriangular, MergesTheFactorsOfAllRanks) {
  constexpr Eigen::Index r = 7;
  for (int ranks = 1; ranks <= 6; ++ranks) {
    std::mt19937_64 rng(100 + static_cast<unsigned>(ranks));
    std::vector<Eigen::MatrixXd> factors;
    Eigen::MatrixXd expected = Eigen::MatrixXd::Zero(r, r);
    for (int k = 0; k < ranks; ++k) {
      factors.push_back(random_upper(rng, r));
      expected += factors.back().transpose() * factors.back();
    }
    struct Outcome {
      Eigen::MatrixXd R;
      std::uint64_t sent = 0;
    };
    const std::vector<Outcome> got = on_ranks<Outcome>(ranks, [&](Communicator& comm) {
      Eigen::MatrixXd R = factors[static_cast<std::size_t>(comm.rank())];
      combine_triangular(comm, R);
      return Outcome{R, comm.bytes_sent()};
    });
    const Eigen::MatrixXd& R = got.front().R;
    EXPECT_LT((R.transpose() * R - expected).norm(), 1e-12 * expected.norm()) << ranks << " ranks";
    EXPECT_EQ(Eigen::MatrixXd(R.triangularView<Eigen::StrictlyLower>()).norm(), 0);
    EXPECT_EQ(got.front().sent, 0u);
    for (int k = 1; k < ranks; ++k)
      EXPECT_EQ(got[static_cast<std::size_t>(k)].sent, r * r * sizeof(double)) << "rank " << k;
  }
}

TEST(CombineTriangular, AnOverflowedFactorMakesTheResultNaN) {
  const std::vector<Eigen::MatrixXd> got = on_ranks<Eigen::MatrixXd>(3, [](Communicator& comm) {
    Eigen::MatrixXd R = Eigen::MatrixXd::Identity(4, 4);
    if (comm.rank() == 2) R(0, 3) = std::numeric_limits<double>::infinity();
    combine_triangular(comm, R);
    return R;
  });
  EXPECT_TRUE(got.front().array().isNaN().all());
}

std::vector<Experiment> records(const std::vector<Eigen::Index>& lengths) {
  std::vector<Experiment> out;
  for (const Eigen::Index N : lengths)
    out.push_back({Eigen::MatrixXd::Zero(1, N), Eigen::MatrixXd::Zero(1, N)});
  return out;
}

// The ranks' window blocks, in rank order, are the windows of all experiments in a row, each
// once; the shares differ by at most one window; each block stays within chunk and record.
TEST(WindowShares, EveryWindowOnceInEqualShares) {
  const std::vector<Experiment> data = records({40, 300, 97});
  const MemorySource source(data);
  constexpr Eigen::Index s = 3, chunk = 50;
  for (int ranks = 1; ranks <= 9; ++ranks) {
    std::size_t experiment = 0;
    Eigen::Index next = 0, smallest = std::numeric_limits<Eigen::Index>::max(), largest = 0;
    for (int k = 0; k < ranks; ++k) {
      Eigen::Index share = 0;
      for (const detail::WindowBlock& b : detail::window_blocks(source, s, chunk, k, ranks)) {
        if (b.experiment != experiment) {
          EXPECT_EQ(next, hankel_columns(source.samples(experiment), s)) << "record " << experiment;
          EXPECT_EQ(b.experiment, experiment + 1);
          experiment = b.experiment;
          next = 0;
        }
        EXPECT_EQ(b.first, next) << ranks << " ranks, rank " << k;
        EXPECT_GE(b.windows, 1);
        EXPECT_LE(b.windows, chunk);
        next += b.windows;
        share += b.windows;
      }
      smallest = std::min(smallest, share);
      largest = std::max(largest, share);
    }
    EXPECT_EQ(experiment, data.size() - 1);
    EXPECT_EQ(next, hankel_columns(source.samples(experiment), s));
    EXPECT_LE(largest - smallest, 1) << ranks << " ranks";
  }
}

TEST(OwnedExperiments, EachExperimentHasOneOwner) {
  const std::vector<Experiment> data = records({40, 300, 97, 5, 5});
  const MemorySource source(data);
  EXPECT_EQ(owned_experiments(source, 0, 1), (std::vector<std::size_t>{0, 1, 2, 3, 4}));
  for (int ranks = 2; ranks <= 8; ++ranks) {
    std::vector<int> owners(data.size(), 0);
    for (int k = 0; k < ranks; ++k)
      for (const std::size_t j : owned_experiments(source, k, ranks)) ++owners.at(j);
    EXPECT_EQ(owners, std::vector<int>(data.size(), 1)) << ranks << " ranks";
  }
  // The 300-sample record's middle (sample 190 of 447) lies in rank 1's third of the samples.
  EXPECT_EQ(owned_experiments(source, 1, 3), (std::vector<std::size_t>{1}));
}

struct RanksCase {
  const char* name;
  RFactorStrategy rfactor;
  double snr_db;
  int ranks;
  BdMethod bd = BdMethod::kJointLeastSquares;
  X0Method x0 = X0Method::kLeastSquares;
  bool remove_mean = false;
};

// GoogleTest prints the case by its name, not as bytes.
void PrintTo(const RanksCase& k, std::ostream* out) { *out << k.name; }

class IdentifyOnRanks : public ::testing::TestWithParam<RanksCase> {};

// P ranks give rank 0 the one-process model to rounding (relative Markov difference 1e-10),
// with the same order, strategy, every experiment's x0 and the fit check.
TEST_P(IdentifyOnRanks, RankZeroHasTheOneProcessModel) {
  const RanksCase& k = GetParam();
  const testing::Case c = testing::make_case(41, 4, 2, 3, 3, 500, k.snr_db);
  // Chunks of 150: several blocks per record, so records are split between ranks.
  IdentifyOptions options = testing::order4_options(k.rfactor, k.remove_mean, 150);
  options.bd = k.bd;
  options.x0 = k.x0;
  const MemorySource source(c.data.experiments);
  const IdentifyResult one = identify(source, options);
  ASSERT_EQ(one.status, IdentifyStatus::kSuccess) << one.message;
  const std::vector<IdentifyResult> ranks = on_ranks<IdentifyResult>(
      k.ranks, [&](Communicator& comm) { return identify(source, options, comm); });
  const IdentifyResult& root = ranks.front();
  ASSERT_EQ(root.status, IdentifyStatus::kSuccess) << root.message;
  EXPECT_EQ(root.rfactor_used, one.rfactor_used);
  EXPECT_EQ(root.order, one.order);
  EXPECT_LT(metrics::markov_rel_error(one.model, root.model), 1e-10);
  EXPECT_LT((root.singular_values - one.singular_values).norm(),
            1e-10 * one.singular_values.norm());
  ASSERT_EQ(root.x0.size(), one.x0.size());
  // x0 is not similarity invariant, but both runs take the same SVD basis up to rounding.
  for (std::size_t j = 0; j < one.x0.size(); ++j)
    EXPECT_LT((root.x0[j] - one.x0[j]).norm(), 1e-7 * (1 + one.x0[j].norm())) << "x0 " << j;
  EXPECT_NEAR(root.stability.fit_before, one.stability.fit_before, 1e-10);
  EXPECT_NEAR(root.condition.x0, one.condition.x0, 1e-6 * one.condition.x0);
  for (const IdentifyResult& other : ranks)
    EXPECT_LT(metrics::markov_rel_error(one.model, other.model), 1e-10) << "B, D on every rank";
}

constexpr double kNoiseFree = std::numeric_limits<double>::infinity();
INSTANTIATE_TEST_SUITE_P(
    Strategies,
    IdentifyOnRanks,
    ::testing::Values(RanksCase{"gram_noisy_3", RFactorStrategy::kGram, 30, 3},
                      RanksCase{"gram_noisy_2", RFactorStrategy::kAuto, 30, 2},
                      RanksCase{"stream_exact_3", RFactorStrategy::kStream, kNoiseFree, 3},
                      // more ranks than experiments: some ranks hold only windows
                      RanksCase{"auto_exact_5", RFactorStrategy::kAuto, kNoiseFree, 5},
                      RanksCase{"eq11_eq16_mean_3",
                                RFactorStrategy::kGram,
                                30,
                                3,
                                BdMethod::kEq11,
                                X0Method::kEq16,
                                true}),
    [](const ::testing::TestParamInfo<RanksCase>& param) { return param.param.name; });

// The dense QR holds all data in one process: refused on every rank, with the hint.
TEST(IdentifyOnRanks, DenseQrNeedsOneProcess) {
  const testing::Case c = testing::make_case(41, 2, 1, 2, 2, 300);
  IdentifyOptions options;
  options.order = 2;
  options.rfactor = RFactorStrategy::kDenseQr;
  const MemorySource source(c.data.experiments);
  try {
    on_ranks<int>(2, [&](Communicator& comm) {
      identify(source, options, comm);
      return 0;
    });
    FAIL() << "expected std::invalid_argument";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("gram, stream or auto under mpirun"), std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace locoid
