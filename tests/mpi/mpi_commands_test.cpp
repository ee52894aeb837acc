// `mpirun --oversubscribe -np P locoid identify` against one process (docs/scale.md, "Beyond one
// machine"): the model rank 0 writes is the one-process model to 1e-10 (relative Markov
// difference) on noisy data (gram) and on noise-free data (stream), for P = 2, 3 and more ranks
// than experiments; each rank reads only its share of the samples and sends O(r^2) doubles.
// `mpirun -np 3 locoid learn` writes the one-process locomotion model.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include "metrics/model_scores.hpp"
#include "reference/io/hdf5_files.hpp"
#include "reference/io/locomotion_model_file.hpp"
#include "tests/reference/locomotion/expect_same_model.hpp"

namespace locoid {
namespace {

namespace fs = std::filesystem;

struct Traffic {
  std::uint64_t read = 0, sent = 0;
};

class MpiCommand : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("locoid-mpi-test-" + std::to_string(::getpid()));
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  fs::path path(const std::string& name) const { return dir_ / name; }

  // Runs a shell command in the test's directory; its exit code, stderr in last_stderr_.
  int run(const std::string& command) {
    const std::string line =
        "cd '" + dir_.string() + "' && " + command + " >stdout.txt 2>stderr.txt";
    const int status = std::system(line.c_str());
    std::ifstream in(path("stderr.txt"));
    std::stringstream text;
    text << in.rdbuf();
    last_stderr_ = text.str();
    return status;
  }
  void run_ok(const std::string& command) {
    ASSERT_EQ(run(command), 0) << command << "\n" << last_stderr_;
  }

  void synth(const std::string& file, const std::string& options) {
    run_ok(std::string(LOCOID_EXE) +
           " synth lti --states 3 --inputs 2 --outputs 3 --samples 2000 --seed 7 " + options +
           " -o " + file);
  }

  // `locoid identify` on P ranks (P = 0: without mpirun); the per-rank traffic of --verbose.
  std::vector<Traffic> identify(int ranks,
                                const std::string& data,
                                const std::string& model,
                                const std::string& options) {
    const std::string locoid = std::string(LOCOID_EXE) + " identify " + data + " -o " + model +
                               " --order 3 --block-rows 6 --verbose " + options;
    const std::string launcher =
        ranks == 0 ? std::string()
                   : std::string(MPIEXEC) + " --oversubscribe -np " + std::to_string(ranks) + " ";
    run_ok(launcher + locoid);
    std::vector<Traffic> out;
    const std::regex line(R"(rank (\d+) of \d+: read (\d+) bytes of samples, sent (\d+) bytes)");
    for (auto it = std::sregex_iterator(last_stderr_.begin(), last_stderr_.end(), line);
         it != std::sregex_iterator();
         ++it)
      out.push_back({std::stoull((*it)[2]), std::stoull((*it)[3])});
    EXPECT_EQ(out.size(), static_cast<std::size_t>(ranks == 0 ? 1 : ranks)) << last_stderr_;
    return out;
  }

  // The model of P ranks against the one-process model of the same options.
  void expect_same_model(int ranks, const std::string& data, const std::string& given) {
    // One process reads a dataset of at most one chunk in one piece (app/identify.cpp). A chunk
    // of one record's 2000 samples keeps it on the chunked path, whose traffic the ranks' is
    // compared with, and still holds each record's windows in one block, as the default does.
    const std::string options = given + " --chunk-samples 2000";
    const std::vector<Traffic> one = identify(0, data, "one.h5", options);
    const std::vector<Traffic> many = identify(ranks, data, "many.h5", options);
    const io::ModelFile a = io::read_model(path("one.h5")), b = io::read_model(path("many.h5"));
    EXPECT_LT(metrics::markov_rel_error(a.model, b.model), 1e-10) << ranks << " ranks";
    EXPECT_EQ(std::get<std::string>(a.attributes.at("rfactor")),
              std::get<std::string>(b.attributes.at("rfactor")));
    ASSERT_EQ(b.x0.size(), a.x0.size());
    ASSERT_EQ(one.size(), 1u);
    // Each rank reads a part, and together they read what one process reads (plus the 2s - 1
    // samples that follow each extra block); r = 2 s (m + p) = 60 rows: a rank sends at most an
    // r x r factor and small sums.
    constexpr std::uint64_t r = 60, bound = 8 * r * r + 32768;
    std::uint64_t read = 0;
    for (std::size_t k = 0; k < many.size(); ++k) {
      EXPECT_LT(many[k].read, one[0].read) << "rank " << k << " read everything";
      EXPECT_LE(many[k].sent, bound) << "rank " << k;
      read += many[k].read;
    }
    EXPECT_LT(read, one[0].read * 21 / 20);
    EXPECT_GE(read, one[0].read);
    EXPECT_GT(many.back().sent, 0u);
  }

  fs::path dir_;
  std::string last_stderr_;
};

TEST_F(MpiCommand, NoisyDataGramOnThreeAndTwoRanks) {
  synth("noisy.h5", "--experiments 3 --snr 30");
  expect_same_model(3, "noisy.h5", "");
  expect_same_model(2, "noisy.h5", "--remove-mean");
}

TEST_F(MpiCommand, NoiseFreeDataStreamOnThreeRanks) {
  synth("exact.h5", "--experiments 3");
  expect_same_model(3, "exact.h5", "--rfactor stream");
}

// Four ranks, two experiments: the records' windows are split between ranks.
TEST_F(MpiCommand, MoreRanksThanExperiments) {
  synth("two.h5", "--experiments 2");
  expect_same_model(4, "two.h5", "--rfactor stream");
}

// A rank that fails ends the job with its error instead of leaving the others waiting.
TEST_F(MpiCommand, AFailureEndsTheJob) {
  const int status = run(std::string(MPIEXEC) + " --oversubscribe -np 2 " + LOCOID_EXE +
                         " identify missing.h5 -o model.h5");
  EXPECT_NE(status, 0);
  EXPECT_NE(last_stderr_.find("locoid: error: rank"), std::string::npos) << last_stderr_;
  EXPECT_FALSE(fs::exists(path("model.h5")));
}

// `locoid learn` on 3 ranks (its seven sub-models split between them, rank 0 writing) writes
// the model file of one process.
TEST_F(MpiCommand, LearnOnThreeRanksWritesTheOneProcessModel) {
  run_ok(std::string(LOCOID_EXE) + " synth walk --trials 6 --fps 30 --seed 4 -o trials");
  const std::string learn = std::string(LOCOID_EXE) + " learn trials/walk_00[0-5].bvh -o ";
  ASSERT_NO_FATAL_FAILURE(run_ok(learn + "one.h5"));
  ASSERT_NO_FATAL_FAILURE(
      run_ok(std::string(MPIEXEC) + " --oversubscribe -np 3 " + learn + "many.h5"));
  test::expect_same_sub_models(io::read_locomotion_model(path("one.h5")),
                               io::read_locomotion_model(path("many.h5")),
                               "mpirun -np 3");
}

}  // namespace
}  // namespace locoid
