// score_model on a dataset file read in chunks (io::DatasetReader): the same scores as on the
// experiments in memory, whatever the chunk length (locoid score, docs/scale.md).
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cstdint>
#include <filesystem>
#include <string>

#include "metrics/model_scores.hpp"
#include "reference/io/dataset_reader.hpp"
#include "reference/io/file_error.hpp"
#include "reference/io/hdf5_files.hpp"
#include "synthetic/random_system.hpp"

namespace locoid::metrics {
namespace {

namespace fs = std::filesystem;

constexpr double kRelTol = 1e-12;

fs::path scratch(const std::string& name) {
  return fs::temp_directory_path() /
         ("locoid_chunked_score_" + std::to_string(::getpid()) + "_" + name);
}

// A random (n, m, p) system and its experiments of N_j in [shortest, longest], 20 dB.
synthetic::SyntheticData problem(std::uint64_t seed,
                                 Eigen::Index n,
                                 Eigen::Index m,
                                 Eigen::Index p,
                                 Eigen::Index experiments,
                                 Eigen::Index shortest,
                                 Eigen::Index longest) {
  return synthetic::random_problem(
      seed,
      {.n = n, .m = m, .p = p},
      {.experiments = experiments, .samples_min = shortest, .samples_max = longest, .snr_db = 20});
}

void expect_same(const Eigen::VectorXd& expected, const Eigen::VectorXd& got, Eigen::Index chunk) {
  ASSERT_EQ(expected.size(), got.size());
  for (Eigen::Index i = 0; i < expected.size(); ++i)
    EXPECT_LE(std::abs(expected(i) - got(i)), kRelTol * std::abs(expected(i)))
        << "channel " << i << ", chunk " << chunk << ": " << expected(i) << " vs " << got(i);
}

// Chunks of 7, 64 and 1000 samples (shorter than a record, and longer than the shortest) and
// whole records, against the in-memory scores; with an operating point, so that the chunks are
// centered too.
TEST(ChunkedScore, AnyChunkLengthGivesTheInMemoryScores) {
  synthetic::SyntheticData data = problem(41, 4, 2, 3, 3, 600, 1500);
  const OperatingPoint op{Eigen::VectorXd::Constant(2, 0.3), Eigen::VectorXd::Constant(3, -1.5)};
  for (Experiment& e : data.experiments) {
    e.u.colwise() += op.u_mean;
    e.y.colwise() += op.y_mean;
  }
  StateSpaceModel estimate = data.truth;  // a model that does not fit exactly
  estimate.A *= 0.97;
  estimate.D.array() += 0.05;
  const fs::path file = scratch("data.h5");
  io::DatasetFile dataset;
  dataset.experiments = data.experiments;
  dataset.truth = data.truth;
  io::write_dataset(file, dataset);

  const ModelScores in_memory = score_model(data.truth, estimate, data.experiments, data.x0, op);
  const io::DatasetReader reader(file);
  Eigen::Index longest = 0;
  for (const Experiment& e : data.experiments) longest = std::max(longest, e.samples());
  for (const Eigen::Index chunk :
       {Eigen::Index{7}, Eigen::Index{64}, Eigen::Index{1000}, longest}) {
    const ModelScores chunked = score_model(data.truth, estimate, reader, data.x0, op, chunk);
    expect_same(in_memory.fit.fit_percent, chunked.fit.fit_percent, chunk);
    expect_same(in_memory.fit.vaf_percent, chunked.fit.vaf_percent, chunk);
    EXPECT_EQ(*in_memory.markov_rel_error, *chunked.markov_rel_error);
    EXPECT_EQ(in_memory.spectral_radius, chunked.spectral_radius);
  }
  EXPECT_LT(in_memory.fit.fit_percent_min, 99.0);  // a fit that the rounding could move
  fs::remove(file);
}

TEST(ChunkedScore, BadInputIsOneClearError) {
  const synthetic::SyntheticData data = problem(42, 2, 1, 2, 1, 100, 100);
  const fs::path file = scratch("bad.h5");
  io::DatasetFile dataset;
  dataset.experiments = data.experiments;
  io::write_dataset(file, dataset);
  const io::DatasetReader reader(file);
  EXPECT_THROW(simulation_fit(data.truth, reader, data.x0, {}, 0), std::invalid_argument);
  StateSpaceModel wider = data.truth;
  wider.B = Eigen::MatrixXd::Zero(2, 2);
  wider.D = Eigen::MatrixXd::Zero(2, 2);
  try {
    simulation_fit(wider, reader, data.x0);
    ADD_FAILURE() << "a model with 2 inputs scored on data with 1";
  } catch (const std::invalid_argument& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("expected the model's 2 inputs"), std::string::npos) << what;
    EXPECT_NE(what.find("hint"), std::string::npos) << what;
  }
  fs::remove(file);
}

}  // namespace
}  // namespace locoid::metrics
