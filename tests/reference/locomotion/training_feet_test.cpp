// What the training captures' own feet say (reference/locomotion/training_feet.hpp).
#include "reference/locomotion/training_feet.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "reference/locomotion/learn.hpp"
#include "tests/reference/locomotion/procedural_captures.hpp"

namespace locoid {
namespace {

TEST(TrainingFeet, TheProceduralWalkersSwingRisesAndFallsAboveAStillStance) {
  // The procedural walker stands its toe on the floor and swings it in one arc: the stance
  // height is under a centimetre (its toe joint rolls by millimetres), the swing profile is
  // near the floor at both ends and peaks inside the swing at the walker's clearance (its toes
  // peak at 5-15 cm, tests/synthetic; early, at a fifth of the swing, as a human toe does).
  const LocomotionModel model = learn_locomotion(test::procedural_captures(8, 5), {});
  const TrainingFeet feet = training_feet(model);
  EXPECT_GE(feet.stance_height_m, 0);
  EXPECT_LT(feet.stance_height_m, 0.01);
  ASSERT_EQ(feet.swing_height_m.size(), kSwingProfileBins);
  Eigen::Index peak = 0;
  const double highest = feet.swing_height_m.maxCoeff(&peak);
  EXPECT_GT(highest, 0.05);
  EXPECT_LT(highest, 0.15);
  EXPECT_GE(peak, 1);
  EXPECT_LT(peak, kSwingProfileBins - 1);
  EXPECT_LT(feet.swing_height_m(0), 0.5 * highest);
  EXPECT_LT(feet.swing_height_m(kSwingProfileBins - 1), 0.5 * highest);
  // learn stores what training_feet says.
  EXPECT_EQ(model.swing_height_m, feet.swing_height_m);
  EXPECT_EQ(model.stance_height_m, feet.stance_height_m);
}

TEST(TrainingFeet, SwingHeightAtInterpolatesBetweenTheBinsAndHoldsBeyondThem) {
  Eigen::VectorXd profile = Eigen::VectorXd::LinSpaced(kSwingProfileBins, 0.0, 0.15);
  const double bin = 1.0 / static_cast<double>(kSwingProfileBins);
  EXPECT_DOUBLE_EQ(swing_height_at(profile, 0.0), 0.0);  // before the first bin's middle
  EXPECT_DOUBLE_EQ(swing_height_at(profile, 1.0), 0.15);
  EXPECT_NEAR(swing_height_at(profile, 1.5 * bin), 0.01, 1e-12);  // bin 1's middle
  EXPECT_NEAR(swing_height_at(profile, 2.0 * bin), 0.015, 1e-12);
  EXPECT_DOUBLE_EQ(swing_height_at(Eigen::VectorXd(), 0.5), 0.0);  // no profile: no lift
}

}  // namespace
}  // namespace locoid
