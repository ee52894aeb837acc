// The ranks of identify() (communicator.hpp) simulated by threads of one process: the TSQR merge,
// the shares of windows and experiments, and identify() on P ranks against one process. The MPI
// build runs the same code under mpirun in tests/mpi.
#include "reference/ident/communicator.hpp"

#include <gtest/gtest.h>

#include <exception>
#include <limits>
#include <ostream>
#include <random>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "metrics/model_scores.hpp"
#include "reference/ident/detail/hankel_gram.hpp"
#include "reference/ident/hankel.hpp"
#include "reference/ident/identify.hpp"
#include "tests/reference/ident/test_systems.hpp"
#include "tests/reference/ident/thread_ranks.hpp"

namespace locoid {
namespace {

using testing::on_ranks;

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
                      // qr folds like stream and drops the rank-deficient columns on each rank
                      RanksCase{"qr_exact_3", RFactorStrategy::kDenseQr, kNoiseFree, 3},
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

// share: values of a length only their owner knows reach every rank, whoever owns them.
TEST(Share, TheOwnersValuesReachEveryRank) {
  for (const int ranks : {1, 2, 3}) {
    for (int owner = 0; owner < ranks; ++owner) {
      const std::vector<std::vector<double>> got =
          on_ranks<std::vector<double>>(ranks, [&](Communicator& comm) {
            std::vector<double> values;
            if (comm.rank() == owner) values = {1.5, -2.0, static_cast<double>(owner)};
            share(comm, owner, values);
            return values;
          });
      for (const std::vector<double>& values : got)
        EXPECT_EQ(values, (std::vector<double>{1.5, -2.0, static_cast<double>(owner)}))
            << "owner " << owner << " of " << ranks;
    }
  }
}

// Longest processing time first: the costliest jobs spread over the ranks, the cheap ones fill
// the least loaded; one rank takes everything.
TEST(BalancedOwners, CostliestFirstToTheLeastLoadedRank) {
  const std::vector<double> costs = {1, 8, 3, 8, 2};
  EXPECT_EQ(balanced_owners(costs, 1), (std::vector<int>{0, 0, 0, 0, 0}));
  // 8 -> 0, 8 -> 1, 3 -> 2, 2 -> 2, 1 -> 2 (loads 8, 8, 6)
  EXPECT_EQ(balanced_owners(costs, 3), (std::vector<int>{2, 0, 2, 1, 2}));
  // 8 -> 0, 8 -> 1, 3 -> 0, 2 -> 1, 1 -> 1 (loads 11, 11)
  EXPECT_EQ(balanced_owners(costs, 2), (std::vector<int>{1, 0, 0, 1, 1}));
  EXPECT_EQ(balanced_owners(costs, 7), (std::vector<int>{4, 0, 2, 1, 3}));
}

}  // namespace
}  // namespace locoid
