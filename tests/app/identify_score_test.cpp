// app/identify and app/score: a dataset file and the same experiments in memory give the same
// model and scores; options are checked before anything is read; what is written is the result.

#include <gtest/gtest.h>

#include <cstdint>
#include <filesystem>
#include <stdexcept>
#include <string>

#include "app/identify.hpp"
#include "app/score.hpp"
#include "app/synth.hpp"
#include "tests/app/support.hpp"

namespace locoid::app {
namespace {

// Noise-free data of a known system: identify recovers it to rounding.
io::DatasetFile noise_free_dataset(const std::string& file = "") {
  SynthLtiRequest r;
  r.system = {.n = 3, .m = 2, .p = 2};
  r.experiments.experiments = 2;
  r.experiments.samples_min = 400;
  r.seed = 11;
  r.output = file;
  return run_synth_lti(r).dataset;
}

IdentifyOptions fixed_order() {
  IdentifyOptions o;
  o.order = 3;
  o.block_rows = 8;
  return o;
}

std::string identify_message(const IdentifyRequest& r) {
  return test::invalid_argument_of([&] { run_identify(r); });
}

TEST(Identify, FileAndMemoryGiveTheSameModel) {
  const test::ScratchDir dir("identify");
  const io::DatasetFile data = noise_free_dataset(dir / "d.h5");
  const io::DatasetFile memory = io::read_dataset(dir / "d.h5");
  const IdentifyResult from_file =
      run_identify({.dataset = dir / "d.h5", .options = fixed_order(), .output = dir / "m.h5"});
  const IdentifyResult in_memory =
      run_identify({.dataset = memory.experiments, .options = fixed_order()});
  ASSERT_EQ(from_file.status, IdentifyStatus::kSuccess) << from_file.message;
  ASSERT_EQ(in_memory.status, IdentifyStatus::kSuccess) << in_memory.message;
  EXPECT_TRUE(from_file.traffic.empty());  // not asked for

  // What was written is the result.
  const io::ModelFile written = io::read_model(dir / "m.h5");
  EXPECT_EQ(written.model.A, from_file.model.model.A);
  EXPECT_EQ(written.x0.size(), 2u);

  // Both are the truth up to a similarity: 1e-9 on noise-free data (measured ~1e-14).
  for (const IdentifyResult* r : {&from_file, &in_memory}) {
    const ScoreResult s = run_score({.dataset = memory, .model = r->model});
    ASSERT_TRUE(s.scores.markov_rel_error);
    EXPECT_LT(*s.scores.markov_rel_error, 1e-9);
  }
}

TEST(Identify, MeasuresTrafficWhenAsked) {
  const test::ScratchDir dir("identify_traffic");
  noise_free_dataset(dir / "d.h5");
  const IdentifyResult r =
      run_identify({.dataset = dir / "d.h5", .options = fixed_order(), .measure_traffic = true});
  ASSERT_EQ(r.traffic.size(), 1u);  // one process
  EXPECT_GT(r.traffic[0].bytes_read, 0u);
  EXPECT_EQ(r.traffic[0].bytes_sent, 0u);
}

// A dataset of at most one chunk is read once (each of identify's passes would read it again);
// a larger one chunk by chunk, every pass reading it, to the same model.
TEST(Identify, ASmallDatasetIsReadInOnePiece) {
  const test::ScratchDir dir("identify_whole");
  noise_free_dataset(dir / "d.h5");
  const std::uint64_t bytes = 2 * 400 * (2 + 2) * 8;  // 2 records of 400 samples, m + p = 4
  IdentifyRequest whole{.dataset = dir / "d.h5", .options = fixed_order(), .measure_traffic = true};
  IdentifyRequest chunked = whole;
  chunked.options.chunk_samples = 400;  // 800 samples in all: more than one chunk
  const IdentifyResult a = run_identify(whole), b = run_identify(chunked);
  ASSERT_EQ(a.traffic.size(), 1u);
  ASSERT_EQ(b.traffic.size(), 1u);
  EXPECT_EQ(a.traffic[0].bytes_read, bytes);
  EXPECT_GT(b.traffic[0].bytes_read, 2 * bytes);  // the correlations, B/D and fit passes at least
  EXPECT_EQ(a.model.model.A.rows(), 3);
  // The same arithmetic on the same samples (chunks of 400 samples hold each record whole).
  EXPECT_EQ(a.model.model.A, b.model.model.A);
}

// A dataset larger than a chunk (a small one is read whole, in moments, with no progress).
TEST(Identify, ReportsTheSamplesReadInPassesOverTheFile) {
  const test::ScratchDir dir("identify_progress");
  std::uint64_t samples = 0;
  noise_free_dataset(dir / "d.h5");
  for (const Experiment& e : io::read_dataset(dir / "d.h5").experiments)
    samples += static_cast<std::uint64_t>(e.samples());
  std::uint64_t calls = 0, last = 0, per_pass = 0;
  bool growing = true;
  IdentifyOptions chunked = fixed_order();
  chunked.chunk_samples = 400;  // 800 samples in all
  const IdentifyResult r =
      run_identify({.dataset = dir / "d.h5",
                    .options = chunked,
                    .on_samples_read = [&](std::uint64_t read, std::uint64_t pass) {
                      growing = growing && read > last;
                      last = read;
                      per_pass = pass;
                      ++calls;
                    }});
  ASSERT_EQ(r.status, IdentifyStatus::kSuccess) << r.message;
  EXPECT_GT(calls, 0u);
  EXPECT_TRUE(growing);
  EXPECT_EQ(per_pass, samples);
  // The R factor and the joint B/D and x0 least squares each read the whole file.
  EXPECT_GE(last, 2 * per_pass);
}

TEST(Identify, BadOptionsFailBeforeTheDatasetIsRead) {
  const test::ScratchDir dir("identify_bad");
  IdentifyRequest r{
      .dataset = dir / "missing.h5", .options = fixed_order(), .output = dir / "m.h5"};
  r.options.block_rows = 3;
  EXPECT_EQ(identify_message(r),
            "--order 3 must be smaller than --block-rows 3 (hint: raise --block-rows or leave it "
            "auto)");
  r.options = fixed_order();
  r.options.threads = 0;
  EXPECT_NE(identify_message(r).find("--threads"), std::string::npos);
  r.options = fixed_order();
  r.options.stability_margin = 1;
  EXPECT_NE(identify_message(r).find("--stability-margin"), std::string::npos);
  r.options = fixed_order();
  r.options.chunk_samples = 0;
  EXPECT_NE(identify_message(r).find("--chunk-samples"), std::string::npos);
  EXPECT_FALSE(std::filesystem::exists(dir / "m.h5"));
}

TEST(Score, FileAndMemoryAgree) {
  const test::ScratchDir dir("score");
  noise_free_dataset(dir / "d.h5");
  run_identify({.dataset = dir / "d.h5", .options = fixed_order(), .output = dir / "m.h5"});
  const ScoreResult files = run_score({.dataset = dir / "d.h5", .model = dir / "m.h5"});
  const ScoreResult memory = run_score({.dataset = io::read_dataset(dir / "d.h5"),
                                        .model = io::read_model(dir / "m.h5"),
                                        .dataset_name = "mine",
                                        .model_name = "theirs"});
  EXPECT_EQ(files.dataset, dir / "d.h5");  // a file is named by its path
  EXPECT_EQ(memory.dataset, "mine");
  EXPECT_EQ(memory.model, "theirs");
  EXPECT_TRUE(files.has_fit);
  EXPECT_EQ(files.truth_order, 3);
  EXPECT_EQ(files.experiments, 2u);
  // The chunked fit and the in-memory one agree to rounding (docs/scale.md: 1e-12 relative).
  EXPECT_NEAR(files.scores.fit.fit_percent_mean, memory.scores.fit.fit_percent_mean, 1e-9);
  EXPECT_EQ(*files.scores.markov_rel_error, *memory.scores.markov_rel_error);
  const nlohmann::json j = files.to_json();
  EXPECT_EQ(j["true_order"], 3);
  EXPECT_EQ(j["implementation"], "reference");
  EXPECT_TRUE(j.contains("markov_rel_error") && j.contains("fit_percent_mean"));
}

TEST(Score, AModelWithoutX0HasNoFit) {
  io::DatasetFile data = noise_free_dataset();
  io::ModelFile model = run_identify({.dataset = data.experiments, .options = fixed_order()}).model;
  model.x0.clear();
  const ScoreResult s = run_score({.dataset = data, .model = model});
  EXPECT_FALSE(s.has_fit);
  EXPECT_TRUE(s.to_json()["fit_percent_mean"].is_null());
}

TEST(Score, AModelOfAnotherShapeIsRefusedByName) {
  io::DatasetFile data = noise_free_dataset();
  io::ModelFile model = run_identify({.dataset = data.experiments, .options = fixed_order()}).model;
  model.model.B = Eigen::MatrixXd::Zero(3, 1);
  model.model.D = Eigen::MatrixXd::Zero(2, 1);
  try {
    run_score({.dataset = data, .model = model, .model_name = "m"});
    ADD_FAILURE() << "scored a model with 1 input against 2";
  } catch (const std::invalid_argument& e) {
    EXPECT_EQ(std::string(e.what()).rfind("m: the model has 1 inputs", 0), 0u) << e.what();
  }
}

}  // namespace
}  // namespace locoid::app
