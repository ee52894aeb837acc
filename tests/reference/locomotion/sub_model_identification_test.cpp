// Model sizes from the data (reference/locomotion/sub_model_identification.hpp): the paper's
// orders where the captures allow them, smaller models for a short set, and a refusal that says
// how long the captures are and what is needed.
#include "reference/locomotion/sub_model_identification.hpp"

#include <gtest/gtest.h>

#include <Eigen/SVD>
#include <stdexcept>
#include <string>
#include <vector>

#include "reference/locomotion/learn.hpp"
#include "reference/skeleton/motion_ops.hpp"
#include "tests/reference/locomotion/procedural_captures.hpp"

namespace locoid {
namespace {

// The first `seconds` of each of `count` procedural walks.
std::vector<Capture> short_captures(int count, double seconds) {
  std::vector<Capture> captures = test::procedural_captures(count, 9);
  for (Capture& c : captures) c.motion = time_window(c.motion, 0, seconds);
  return captures;
}

TEST(ModelSizes, ThePapersOrdersWhereTheDataAllowThem) {
  const LocomotionModel m = learn_locomotion(test::procedural_captures(6, 5), {});
  for (std::size_t k = 0; k < kSubModelCount; ++k) {
    EXPECT_EQ(m.models[k].model.states(), kPaperOrders[k]) << k;
    EXPECT_EQ(m.models[k].block_rows, std::min<Eigen::Index>(2 * kPaperOrders[k], 20)) << k;
  }
}

TEST(ModelSizes, AShortSetLearnsAtTheDefaultsWithSmallerModels) {
  // Three 2.5 s walks (75 frames each at 30 fps): S1 (m + p = 15) fits s = 6, so n = 5.
  const LocomotionModel m = learn_locomotion(short_captures(3, 2.5), {});
  const SubModel& s1 = m.sub(SubModelId::kS1);
  EXPECT_LT(s1.model.states(), kPaperOrders[static_cast<std::size_t>(SubModelId::kS1)]);
  EXPECT_EQ(s1.model.states(), s1.block_rows - 1);
  for (const SubModel& s : m.models) EXPECT_LT(s.model.states(), s.block_rows);
}

TEST(ModelSizes, AChainTooShortForItsFullOutputIsIdentifiedOnItsPrincipalOutputs) {
  // One 2.5 s walk (75 frames): the legs' 12 outputs with their 3 inputs would need 2s x 15
  // Hankel columns, which leaves at most s = 2 (76 - 2s >= 30s); their principal outputs fit a
  // larger s. The model still has every output, its C of the kept rank.
  const std::vector<Capture> captures = short_captures(1, 2.5);
  const LocomotionModel m = learn_locomotion(captures, {});
  const SubModel& s1 = m.sub(SubModelId::kS1);
  ASSERT_GT(s1.principal_outputs, 0);
  EXPECT_LT(s1.principal_outputs, s1.model.outputs());
  EXPECT_EQ(s1.model.outputs(),
            3 * static_cast<Eigen::Index>(m.chains.chain(Chain::kRightLeg).size()));
  EXPECT_GE(s1.block_rows, 3);
  EXPECT_EQ(s1.model.states(), s1.block_rows - 1);
  const Eigen::Index frames = captures.front().motion.frames();
  EXPECT_GE(frames - 2 * s1.block_rows + 1, 2 * s1.block_rows * (3 + s1.principal_outputs));
  Eigen::JacobiSVD<Eigen::MatrixXd> svd(s1.model.C);
  svd.setThreshold(1e-12);  // the expansion's rounding, relative to C's largest singular value
  EXPECT_LE(svd.rank(), s1.principal_outputs);
  // The sizes of the whole set: where the full output fits, every output is identified.
  const LocomotionModel full = learn_locomotion(test::procedural_captures(6, 5), {});
  for (const SubModel& s : full.models) EXPECT_EQ(s.principal_outputs, 0);
}

TEST(ModelSizes, GivenBlockRowsAreUsedAsGiven) {
  LearnOptions o;
  o.block_rows = {8, 8, 8, 8, 8, 8, 8};
  o.orders = {4, 4, 4, 4, 4, 4, 4};
  const LocomotionModel m = learn_locomotion(test::procedural_captures(4, 3), o);
  for (const SubModel& s : m.models) {
    EXPECT_EQ(s.block_rows, 8);
    EXPECT_EQ(s.model.states(), 4);
  }
}

TEST(ModelSizes, TooShortIsRefusedWithEachCapturesLengthAndTheMinimum) {
  try {
    learn_locomotion(short_captures(1, 0.8), {});
    FAIL() << "learned from a 0.8 s capture";
  } catch (const std::invalid_argument& e) {
    const std::string m = e.what();
    EXPECT_EQ(m.rfind("learn: ps: the captures are too short", 0), 0u) << m;
    EXPECT_NE(m.find("trial 0 0.80 s"), std::string::npos) << m;
    EXPECT_NE(m.find("s in all"), std::string::npos) << m;
    EXPECT_NE(m.find("hint: give more or longer walking captures, "), std::string::npos) << m;
    EXPECT_NE(m.find(" s more walking in all"), std::string::npos) << m;
  }
}

}  // namespace
}  // namespace locoid
