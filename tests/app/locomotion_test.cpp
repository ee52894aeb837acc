// app/learn, app/walk, app/eval on procedural walks written by app/synth: a model and a path given
// as files or in memory walk the same motion; the flags' checks come before anything is read.

#include <gtest/gtest.h>

#include <filesystem>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "app/eval.hpp"
#include "app/learn.hpp"
#include "app/synth.hpp"
#include "app/walk.hpp"
#include "reference/io/atomic_file.hpp"
#include "reference/io/bvh.hpp"
#include "reference/io/locomotion_model_file.hpp"
#include "reference/io/path_json.hpp"
#include "reference/locomotion/learn.hpp"
#include "tests/app/support.hpp"
#include "tests/reference/locomotion/procedural_captures.hpp"

namespace locoid::app {
namespace {

using test::invalid_argument_of;

// Six procedural trials at 30 fps, learned once for the whole suite (a few seconds).
class Locomotion : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = new test::ScratchDir("locomotion");
    SynthWalkRequest walks;
    walks.trials = 6;
    walks.fps = 30;
    walks.walker.seed = 7;
    walks.output = *dir_ / "walks";
    for (const auto& file : run_synth_walk(walks).written) trials_.push_back(file.string());
    LearnRequest learn{.captures = {trials_.begin(), trials_.end() - 1},
                       .output = *dir_ / "walk.h5",
                       .on_progress = [](std::size_t done,
                                         std::size_t total,
                                         const std::string& unit,
                                         const std::string& detail) {
                         progress_.push_back(std::to_string(done) + "/" + std::to_string(total) +
                                             " " + unit + " " + detail);
                       }};
    model_ = std::make_shared<const LocomotionModel>(run_learn(learn).model);
  }
  static void TearDownTestSuite() {
    model_.reset();
    delete dir_;
  }

  static test::ScratchDir* dir_;
  static std::vector<std::string> trials_;  ///< the last one is held out
  static std::shared_ptr<const LocomotionModel> model_;
  static std::vector<std::string> progress_;  ///< what learn reported, "done/total unit detail"
};

test::ScratchDir* Locomotion::dir_ = nullptr;
std::vector<std::string> Locomotion::trials_;
std::shared_ptr<const LocomotionModel> Locomotion::model_;
std::vector<std::string> Locomotion::progress_;

TEST_F(Locomotion, LearnReportsTheCapturesReadThenTheSubModelsIdentified) {
  ASSERT_EQ(progress_.size(), 5u + 1u + 3u + 1u);  // 5 captures, their end, 3 steps, the end
  EXPECT_EQ(progress_[0], "0/5 captures reading " + trials_[0]);
  EXPECT_EQ(progress_[5], "5/5 captures ");
  EXPECT_EQ(progress_[6], "0/7 sub-models identifying preprocessing, ps");
  EXPECT_EQ(progress_[7], "2/7 sub-models identifying s1, s2, s3");
  EXPECT_EQ(progress_[8], "5/7 sub-models identifying s4, s5");
  EXPECT_EQ(progress_[9], "7/7 sub-models ");
}

TEST_F(Locomotion, LearnWritesTheModelItReturns) {
  const LocomotionModel written = io::read_locomotion_model(*dir_ / "walk.h5");
  EXPECT_EQ(written.frame_time_s, model_->frame_time_s);
  EXPECT_EQ(written.mean_speed_m_s, model_->mean_speed_m_s);
  for (std::size_t k = 0; k < kSubModelCount; ++k)
    EXPECT_EQ(written.models[k].model.A, model_->models[k].model.A) << "sub-model " << k;
}

TEST_F(Locomotion, WalkFromFilesIsWalkFromMemory) {
  Path path;
  path.segments = {LineSegment{3.0}, ArcSegment{2.0, 0.5}};
  io::write_text_atomic(*dir_ / "path.json", io::path_to_json(path).dump());
  WalkRequest from_files{
      .model = *dir_ / "walk.h5", .path_file = *dir_ / "path.json", .output = *dir_ / "out.bvh"};
  WalkRequest in_memory{.model = model_, .path = path};
  const WalkResult a = run_walk(from_files);
  const WalkResult b = run_walk(in_memory);
  ASSERT_GT(a.motion.frames(), 30);
  EXPECT_EQ(a.motion.values, b.motion.values);  // the same model, path and code: bit for bit
  EXPECT_EQ(a.initial, "zero, warmed up on one stride (zig-zag: nearest training trial)");
  const io::BvhFile written = io::read_bvh(from_files.output);
  EXPECT_EQ(written.motion.frames(), a.motion.frames());
}

TEST_F(Locomotion, WalkChecksItsFlagsBeforeReading) {
  const std::string missing = *dir_ / "missing.h5";  // never read: the checks come first
  EXPECT_EQ(invalid_argument_of([&] { run_walk({.model = missing}); }),
            "walk: expected exactly one of --path PATH.json and --pelvis-from CAPTURE.bvh, got "
            "neither");
  EXPECT_NE(invalid_argument_of([&] {
              run_walk({.model = missing, .pelvis_from = "x.bvh", .pelvis_window = {1, 2, 3}});
            }).find("two times in seconds"),
            std::string::npos);
  WalkRequest fast{.model = missing, .pelvis_from = "x.bvh"};
  fast.synthesis.speed_m_s = 1.2;
  EXPECT_NE(invalid_argument_of([&] { run_walk(fast); }).find("--speed applies to --path only"),
            std::string::npos);
}

TEST_F(Locomotion, WalkViewShowsTheWalkBesideTheTrainingCapturesItFinds) {
  Path path;
  path.segments = {LineSegment{3.0}};
  WalkRequest r{.model = model_, .path = path, .output = *dir_ / "viewed.bvh"};
  r.view = *dir_ / "viewed.html";
  const WalkResult walked = run_walk(r);
  ASSERT_EQ(walked.view.files.size(), trials_.size());  // the walk and the 5 training captures
  EXPECT_EQ(walked.view.files[0].file, r.output);
  EXPECT_EQ(walked.view.files[0].frames, walked.motion.frames());
  EXPECT_EQ(walked.view.files[1].file, trials_[0]);
  EXPECT_TRUE(walked.view_missing.empty());
  EXPECT_TRUE(std::filesystem::exists(r.view));
  // A model whose captures are not here: the page shows the walk alone and says which.
  auto moved = std::make_shared<LocomotionModel>(*model_);
  for (TrainingTrial& t : moved->trials) t.name = *dir_ / ("moved/" + t.name);
  r.model = moved;
  const WalkResult alone = run_walk(r);
  EXPECT_EQ(alone.view.files.size(), 1u);
  EXPECT_EQ(alone.view_missing.size(), moved->trials.size());
  // --view is checked before the walk: it needs -o and a page name.
  EXPECT_NE(invalid_argument_of([&] {
              run_walk({.model = *dir_ / "missing.h5", .path = path, .view = "page.html"});
            }).find("needs the walk written: expected -o WALK.bvh"),
            std::string::npos);
}

TEST_F(Locomotion, EvalGivesOneObjectPerCapture) {
  const EvalResult one = run_eval({.model = model_, .captures = {trials_.back()}});
  ASSERT_EQ(one.evaluations.size(), 1u);
  const nlohmann::json j = one.to_json();
  ASSERT_TRUE(j.is_object());  // one capture: the object itself
  EXPECT_EQ(j["capture"], trials_.back());
  EXPECT_TRUE(j["model_foot_locked"]["joint_angle_deg"].contains("per_chain"));
  const EvalResult two =
      run_eval({.model = *dir_ / "walk.h5", .captures = {trials_.back(), trials_.front()}});
  EXPECT_TRUE(two.to_json().is_array());
  EXPECT_EQ(two.to_json().size(), 2u);
  // The same model, in memory or from its file: the same scores.
  EXPECT_EQ(two.evaluations[0].model.position_error_mm, one.evaluations[0].model.position_error_mm);
}

TEST(Eval, BadParametersFailBeforeReading) {
  EvalRequest r{.model = std::string("missing.h5"), .captures = {"missing.bvh"}};
  r.params.contact_height_m = 0;
  EXPECT_NE(invalid_argument_of([&] { run_eval(r); }).find("--contact-height"), std::string::npos);
  r.params = {};
  r.params.moving_average_frames = 0;
  EXPECT_NE(invalid_argument_of([&] { run_eval(r); }).find("--average-frames"), std::string::npos);
}

TEST(Learn, StateMemoryIsCheckedBeforeTheCaptures) {
  LearnRequest r{.captures = {"missing.bvh"}};
  r.options.tuning.gait.state_memory_s = 0;
  EXPECT_EQ(invalid_argument_of([&] { run_learn(r); }),
            "--state-memory: expected a time > 0 s, got 0.000000");
}

TEST(Learn, TuningIsCheckedBeforeTheCaptures) {
  LearnRequest r{.captures = {"missing.bvh"}, .tune = {"foot_lock.no_such_value=1"}};
  EXPECT_NE(invalid_argument_of([&] { run_learn(r); }).find("learn: --tune"), std::string::npos);
}

TEST(Walk, TuningOverridesTheModelsOwnOnACopyAndRefusesLearnValues) {
  const auto model = std::make_shared<const LocomotionModel>(
      learn_locomotion(locoid::test::procedural_captures(6, 5), {}));
  Path line;
  line.segments = {LineSegment{4.0}};
  WalkRequest r{.model = model, .path = line};
  r.tune = {"foot_lock.swing_lift=1.5"};
  const WalkResult tuned = run_walk(r);
  EXPECT_DOUBLE_EQ(tuned.model->tuning.foot_lock.swing_lift, 1.5);
  EXPECT_DOUBLE_EQ(model->tuning.foot_lock.swing_lift, 1.0);
  r.tune = {};
  EXPECT_NE(run_walk(r).motion.values, tuned.motion.values);  // the swing toes lift higher
  r.tune = {"turn.balance=0.3"};
  EXPECT_NE(invalid_argument_of([&] { run_walk(r); }).find("learn --tune"), std::string::npos);
}

TEST(SubModelValues, ListsAndTextFailAlike) {
  const std::vector<long long> seven = {10, 10, 15, 15, 10, 10, 10};
  EXPECT_EQ(sub_model_values(seven, "--orders", 1),
            parse_sub_model_values("10,10,15,15,10,10,10", "--orders", 1));
  const std::vector<long long> one = {12};
  for (Eigen::Index v : sub_model_values(one, "--orders", 1)) EXPECT_EQ(v, 12);
  const std::vector<long long> two = {10, 10};
  const std::string from_list = invalid_argument_of([&] { sub_model_values(two, "--orders", 1); });
  EXPECT_EQ(from_list,
            "--orders: expected 7 values (preprocessing, ps, s1, s2, s3, s4, s5) or one for all, "
            "got 10,10");
  EXPECT_EQ(from_list,
            invalid_argument_of([&] { parse_sub_model_values("10,10", "--orders", 1); }));
  const std::vector<long long> zero = {0};
  EXPECT_EQ(invalid_argument_of([&] { sub_model_values(zero, "--orders", 1); }),
            "--orders: expected comma-separated integers >= 1, got 0");
  EXPECT_NE(invalid_argument_of([&] { parse_sub_model_values("10,x", "--block-rows", 0); }), "");
}

}  // namespace
}  // namespace locoid::app
