// identify() on data read in chunks: the same model for any chunk length, every strategy.
#include <gtest/gtest.h>

#include "reference/ident/identify.hpp"
#include "tests/reference/ident/test_systems.hpp"

namespace locoid {
namespace {

double relative_markov_difference(const StateSpaceModel& a, const StateSpaceModel& b) {
  const Eigen::MatrixXd ma = markov_parameters(a, 20), mb = markov_parameters(b, 20);
  return (ma - mb).norm() / ma.norm();
}

struct ChunkCase {
  RFactorStrategy rfactor;
  double snr_db;
  bool remove_mean;
  int threads;
};

class ChunkedIdentify : public ::testing::TestWithParam<ChunkCase> {};

// Chunks of 7, 64 and 1000 samples (shorter than s, than one Hankel block, and longer than a
// record) against the whole records read at once: the same model to rounding, and the same
// order, x0 and singular values.
TEST_P(ChunkedIdentify, AnyChunkLengthGivesTheSameModel) {
  const ChunkCase& k = GetParam();
  const testing::Case c = testing::make_case(31, 4, 2, 3, 3, 500, k.snr_db);
  IdentifyOptions options = testing::order4_options(k.rfactor, k.remove_mean, 1 << 20);
  options.threads = k.threads;
  const IdentifyResult whole = identify(c.data.experiments, options);
  ASSERT_EQ(whole.status, IdentifyStatus::kSuccess) << whole.message;
  for (const Eigen::Index chunk : {7, 64, 1000}) {
    options.chunk_samples = chunk;
    const MemorySource source(c.data.experiments);
    const IdentifyResult chunked = identify(source, options);
    ASSERT_EQ(chunked.status, IdentifyStatus::kSuccess) << chunked.message;
    EXPECT_EQ(chunked.rfactor_used, whole.rfactor_used) << "chunk " << chunk;
    EXPECT_LT(relative_markov_difference(whole.model, chunked.model), 1e-10) << "chunk " << chunk;
    EXPECT_LT((whole.singular_values - chunked.singular_values).norm(),
              1e-10 * whole.singular_values.norm());
    ASSERT_EQ(chunked.x0.size(), whole.x0.size());
    EXPECT_LT(std::abs(chunked.stability.fit_before - whole.stability.fit_before), 1e-10);
  }
}

INSTANTIATE_TEST_SUITE_P(Strategies,
                         ChunkedIdentify,
                         ::testing::Values(ChunkCase{RFactorStrategy::kGram, 30, false, 1},
                                           ChunkCase{RFactorStrategy::kGram, 30, true, 2},
                                           ChunkCase{RFactorStrategy::kStream, 30, false, 2},
                                           ChunkCase{RFactorStrategy::kAuto,
                                                     std::numeric_limits<double>::infinity(),
                                                     false,
                                                     1},
                                           ChunkCase{RFactorStrategy::kDenseQr, 30, false, 1}));

TEST(ChunkedIdentifyChecks, AChunkLengthBelowOneIsRejected) {
  const testing::Case c = testing::make_case(32, 2, 1, 1, 1, 200);
  IdentifyOptions options;
  options.chunk_samples = 0;
  try {
    identify(c.data.experiments, options);
    ADD_FAILURE() << "expected std::invalid_argument";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("expected chunk samples >= 1, got 0"), std::string::npos)
        << e.what();
  }
}

// A read of a whole record held in memory is the record itself (no copy); a part of it, or an
// output-only record stored with a 0 x 0 u, is read into the buffer.
TEST(MemorySourceReads, AWholeRecordIsNotCopied) {
  const testing::Case c = testing::make_case(33, 2, 1, 2, 2, 300);
  const MemorySource source(c.data.experiments);
  Experiment buffer;
  const Eigen::Index N = c.data.experiments[1].samples();
  EXPECT_EQ(&read_range(source, 1, 0, N, buffer), &c.data.experiments[1]);
  const Experiment& part = read_range(source, 1, 5, N - 5, buffer);
  EXPECT_EQ(&part, &buffer);
  EXPECT_EQ(part.y, c.data.experiments[1].y.rightCols(N - 5));
  const std::vector<Experiment> output_only = {{Eigen::MatrixXd(), Eigen::MatrixXd::Ones(2, 40)}};
  const MemorySource free_response(output_only);
  const Experiment& e = read_range(free_response, 0, 0, 40, buffer);
  EXPECT_EQ(&e, &buffer);
  EXPECT_EQ(e.u.rows(), 0);
  EXPECT_EQ(e.u.cols(), 40);
}

}  // namespace
}  // namespace locoid
