// Whether a walk is one the model learned (reference/locomotion/walk_check.hpp): the ranges.
#include "reference/locomotion/walk_check.hpp"

#include <gtest/gtest.h>

#include <stdexcept>
#include <string>

#include "tests/reference/locomotion/tiny_model.hpp"

namespace locoid {
namespace {

TEST(TrainingRanges, SpanEveryTrialWithAMarginOfAtLeastTheTuningsOwn) {
  LocomotionModel m = test::tiny_model();
  for (double level : {0.1, 2.1}) {
    TrainingTrial t;
    t.pelvis_rotation = Eigen::Matrix3Xd::Constant(3, 4, level);
    for (std::size_t c = 0; c < kChainCount; ++c)
      t.chains[kAllChains[c]] = Eigen::MatrixXd::Constant(3 * test::kTinyChainJoints[c], 4, level);
    m.trials.push_back(t);
  }
  m.tuning.walk_check.training_range_margin_rad = 0.35;
  TrainingRanges r = training_ranges(m);
  EXPECT_DOUBLE_EQ(r.pelvis.lo(0), 0.1);
  EXPECT_DOUBLE_EQ(r.pelvis.hi(0), 2.1);
  EXPECT_DOUBLE_EQ(r.pelvis.margin(0), 1.0);  // half the range, above 0.35
  m.tuning.walk_check.training_range_margin_rad = 1.5;
  r = training_ranges(m);
  EXPECT_DOUBLE_EQ(r.chains[Chain::kLeftArm].margin(2), 1.5);
  // A walk at 3.5 rad is within 2.1 + 1.5; at 3.7 it is not, and the message names the chain.
  Walk w;
  w.pelvis_position = test::straight_path(4, 0, 1, 0.9);
  w.heading_rad = Eigen::VectorXd::Zero(4);
  w.pelvis_rotation = m.trials[0].pelvis_rotation;
  w.chains = m.trials[0].chains;
  w.chains[Chain::kLeftArm](1, 2) = 3.5;
  EXPECT_NO_THROW(check_walk(m, r, w, nullptr));
  w.chains[Chain::kLeftArm](1, 2) = 3.7;
  try {
    check_walk(m, r, w, nullptr, WalkDriver::kCapturedPelvis);
    ADD_FAILURE() << "accepted a walk off the range";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("left_arm exp-map component 1, frame 2"),
              std::string::npos)
        << e.what();
    EXPECT_NE(std::string(e.what()).find("the capture's pelvis drives the model"),
              std::string::npos);
  }
}

}  // namespace
}  // namespace locoid
