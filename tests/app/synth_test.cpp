// app/synth: the dataset in memory is the file's, the flags' checks, the walk trials and their
// sidecars.

#include "app/synth.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <stdexcept>
#include <string>

#include "reference/io/bvh.hpp"
#include "tests/app/support.hpp"

namespace locoid::app {
namespace {

SynthLtiRequest small_request() {
  SynthLtiRequest r;
  r.system = {.n = 3, .m = 2, .p = 2};
  r.experiments.experiments = 2;
  r.experiments.samples_min = 300;
  r.experiments.samples_max = 350;
  r.seed = 5;
  return r;
}

std::string message_of(const SynthLtiRequest& r) {
  return test::invalid_argument_of([&] { run_synth_lti(r); });
}

TEST(SynthLti, InMemoryIsWhatTheFileHolds) {
  const test::ScratchDir dir("synth_lti");
  SynthLtiRequest r = small_request();
  const io::DatasetFile memory = run_synth_lti(r).dataset;
  r.output = dir / "d.h5";
  const SynthLtiResult written = run_synth_lti(r);
  EXPECT_TRUE(written.dataset.experiments.empty());  // made and written one at a time
  const io::DatasetFile file = io::read_dataset(r.output);
  ASSERT_EQ(memory.experiments.size(), 2u);
  ASSERT_EQ(file.experiments.size(), 2u);
  for (std::size_t j = 0; j < 2; ++j) {
    EXPECT_EQ(memory.experiments[j].u, file.experiments[j].u);  // bit for bit: the same draws
    EXPECT_EQ(memory.experiments[j].y, file.experiments[j].y);
    ASSERT_TRUE(file.x0[j]);
    EXPECT_EQ(*memory.x0[j], *file.x0[j]);
  }
  ASSERT_TRUE(memory.truth && file.truth);
  EXPECT_EQ(memory.truth->A, file.truth->A);
  EXPECT_EQ(std::get<std::int64_t>(file.truth_attributes.at("samples_max")), 350);
}

TEST(SynthLti, SamplesMaxZeroTakesSamples) {
  SynthLtiRequest r = small_request();
  r.experiments.samples_max = 0;
  const io::DatasetFile d = run_synth_lti(r).dataset;
  for (const Experiment& e : d.experiments) EXPECT_EQ(e.samples(), 300);
  EXPECT_EQ(std::get<std::int64_t>(d.truth_attributes.at("samples_max")), 300);
}

TEST(SynthLti, BadValuesNameTheFlag) {
  SynthLtiRequest r = small_request();
  r.system.n = 0;
  EXPECT_EQ(message_of(r), "--states: expected a positive integer, got 0");
  r = small_request();
  r.experiments.samples_max = 200;
  EXPECT_EQ(message_of(r), "--samples-max: expected at least --samples (300), got 200");
  r = small_request();
  r.system.min_pole_radius = 0.99;
  EXPECT_NE(message_of(r).find("--min-pole-radius"), std::string::npos);
  r = small_request();
  r.gzip_level = 10;
  EXPECT_NE(message_of(r).find("--gzip"), std::string::npos);
}

TEST(SynthLti, NoFileIsLeftByABadRequest) {
  const test::ScratchDir dir("synth_lti_bad");
  SynthLtiRequest r = small_request();
  r.experiments.experiments = 0;
  r.output = dir / "d.h5";
  EXPECT_THROW(run_synth_lti(r), std::invalid_argument);
  EXPECT_FALSE(std::filesystem::exists(r.output));
}

TEST(SynthWalk, WritesEachTrialWithItsSidecar) {
  const test::ScratchDir dir("synth_walk");
  SynthWalkRequest r;
  r.trials = 2;
  r.fps = 30;
  r.output = dir / "walks";
  const SynthWalkResult result = run_synth_walk(r);
  ASSERT_EQ(result.written.size(), 2u);
  for (const std::filesystem::path& bvh : result.written) {
    std::filesystem::path truth = bvh;
    truth.replace_extension(".truth.json");
    EXPECT_TRUE(std::filesystem::exists(truth)) << truth;
    EXPECT_NEAR(io::read_bvh(bvh).motion.frame_time_s, 1.0 / 30, 1e-6);  // 7 printed digits
  }
  EXPECT_EQ(result.written[1].filename(), "walk_001.bvh");
}

TEST(SynthWalk, BadFlagsAreRefusedBeforeWriting) {
  const test::ScratchDir dir("synth_walk_bad");
  SynthWalkRequest r;
  r.output = dir / "w.bvh";
  r.fps = 5;
  EXPECT_THROW(run_synth_walk(r), std::invalid_argument);
  r.fps = 60;
  r.trials = 2;
  r.path_file = dir / "p.json";
  try {
    run_synth_walk(r);
    ADD_FAILURE() << "accepted --path with --trials";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("--path"), std::string::npos) << e.what();
  }
  EXPECT_FALSE(std::filesystem::exists(r.output));
}

}  // namespace
}  // namespace locoid::app
