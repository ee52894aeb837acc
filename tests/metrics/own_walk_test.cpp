// learn's check of a model's own walk (metrics/own_walk.hpp): silent on models that walk like
// their captures, naming the figure on one that does not (a deliberately shrunk gait, and the
// real single capture that gave one).
#include "metrics/own_walk.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <string>
#include <vector>

#include "reference/io/bvh.hpp"
#include "reference/locomotion/learn.hpp"
#include "tests/data_dir.hpp"
#include "tests/reference/locomotion/procedural_captures.hpp"

namespace locoid::metrics {
namespace {

const LocomotionModel& procedural_model() {
  static const LocomotionModel model = learn_locomotion(test::procedural_captures(6, 5), {});
  return model;
}

TEST(OwnWalk, AModelThatWalksLikeItsCapturesIsNotReported) {
  EXPECT_EQ(own_walk_disagreement(procedural_model()), "");
}

TEST(OwnWalk, LegsThatHardlySwingAreNamedWithTheirFigures) {
  // The legs' outputs about their operating point scaled to a tenth: what bends the knees is then
  // mostly the foot lock lifting the swing toe (measured: 35 deg per stride against the
  // captures' 59, 0.6x; at 0.35 the lift alone kept 0.997x).
  LocomotionModel shrunk = procedural_model();
  for (SubModelId leg : {SubModelId::kS1, SubModelId::kS2}) {
    shrunk.sub(leg).model.C *= 0.1;
    shrunk.sub(leg).model.D *= 0.1;
  }
  const std::string m = own_walk_disagreement(shrunk);
  EXPECT_EQ(m.rfind("the model's own walk (a ", 0), 0u) << m;
  EXPECT_NE(m.find("does not walk like its captures: "), std::string::npos) << m;
  EXPECT_NE(m.find("knee range per stride "), std::string::npos) << m;
  EXPECT_NE(m.find("expected 0.8-1.2x"), std::string::npos) << m;
}

std::vector<Capture> second_actor(const std::vector<std::string>& styles) {
  std::vector<Capture> captures;
  for (const std::string& style : styles) {
    const std::filesystem::path file =
        test::data_dir() / "mocap" / "bandai_namco_dataset1" / ("dataset-1_walk_" + style + ".bvh");
    io::BvhFile b = io::read_bvh(file);
    captures.push_back({file.filename().string(), std::move(b.skeleton), std::move(b.motion)});
  }
  return captures;
}

TEST(OwnWalk, OneTiredCaptureOfTheSecondActorIsReportedAndBothAreNot) {
  if (!std::filesystem::is_directory(test::data_dir() / "mocap" / "bandai_namco_dataset1"))
    GTEST_SKIP() << "no " << (test::data_dir() / "mocap" / "bandai_namco_dataset1")
                 << " (scripts/fetch_data.sh, docs/data.md)";
  // Measured: one 8.2 s capture learns legs whose straight walk swings the knees 46 deg per
  // stride against the capture's 73 (0.63x); with the gait's second capture, 72 against 72.
  const std::string one = own_walk_disagreement(learn_locomotion(second_actor({"tired_001"}), {}));
  EXPECT_NE(one.find("knee range per stride "), std::string::npos) << one;
  EXPECT_EQ(own_walk_disagreement(learn_locomotion(second_actor({"tired_001", "tired_002"}), {})),
            "");
}

}  // namespace
}  // namespace locoid::metrics
