// The cascade table and its run (reference/locomotion/cascade.hpp).
#include "reference/locomotion/cascade.hpp"

#include <gtest/gtest.h>

#include <set>

#include "tests/reference/locomotion/tiny_model.hpp"

namespace locoid {
namespace {

TEST(CascadeTable, DrivesEveryChainOnceFromEarlierSteps) {
  std::set<Chain> driven;
  for (const CascadeLink& link : kCascade) {
    EXPECT_EQ(&cascade_link(link.id), &link);  // in SubModelId order
    if (link.output == CascadeOutput::kChain) {
      EXPECT_TRUE(driven.insert(link.chain).second) << to_string(link.chain);
      EXPECT_EQ(chain_model(link.chain), link.id);
    }
    if (link.input == CascadeInput::kNone || link.input == CascadeInput::kPelvisMotion) continue;
    // A driven input comes from a sub-model of an earlier step.
    EXPECT_LT(cascade_link(input_source(link.input)).step, link.step) << to_string(link.id);
  }
  EXPECT_EQ(driven.size(), kChainCount);
  EXPECT_EQ(cascade_link(input_source(CascadeInput::kLowerNeck)).chain, Chain::kSpine);
}

TEST(CascadeTable, SizesAndExperimentsFollowTheTable) {
  const LocomotionModel m = test::tiny_model();
  for (const CascadeLink& link : kCascade) {
    const auto [inputs, outputs] = cascade_sizes(m.chains, link.id);
    EXPECT_EQ(inputs, m.sub(link.id).model.inputs()) << to_string(link.id);
    // The tiny model has no skeleton: a chain's rows are 3 per joint of its assignment (none).
    EXPECT_EQ(outputs, link.output == CascadeOutput::kChain ? 0 : 3) << to_string(link.id);
  }
  GaitSignals g;
  const Eigen::Index N = 6;
  g.pelvis_position = test::straight_path(N, 0.3, 1.2, 0.9);
  g.path.heading_rad = Eigen::VectorXd::Constant(N, 0.3);
  g.path.zigzag_local = Eigen::Matrix3Xd::Random(3, N);
  g.pelvis_rotation = Eigen::Matrix3Xd::Random(3, N);
  for (std::size_t c = 0; c < kChainCount; ++c)
    g.chains[kAllChains[c]] = Eigen::MatrixXd::Random(3 * test::kTinyChainJoints[c], N);
  const auto e = sub_model_experiments(g, test::kTinyLowerNeck, test::kTinyFrameTime);
  const auto at = [&](SubModelId id) -> const Experiment& {
    return e[static_cast<std::size_t>(id)];
  };
  EXPECT_EQ(at(SubModelId::kPreprocessing).u.rows(), 0);
  EXPECT_EQ(at(SubModelId::kPreprocessing).y, Eigen::MatrixXd(g.path.zigzag_local));
  EXPECT_EQ(at(SubModelId::kPs).u.rows(), kPelvisMotionInputs);
  EXPECT_EQ(at(SubModelId::kPs).y, Eigen::MatrixXd(g.pelvis_rotation));
  EXPECT_EQ(at(SubModelId::kS2).u, Eigen::MatrixXd(g.pelvis_rotation));
  EXPECT_EQ(at(SubModelId::kS2).y, g.chains[Chain::kLeftLeg]);
  EXPECT_EQ(at(SubModelId::kS5).u,
            Eigen::MatrixXd(g.chains[Chain::kSpine].middleRows(3 * test::kTinyLowerNeck, 3)));
  EXPECT_EQ(at(SubModelId::kS5).y, g.chains[Chain::kLeftArm]);
}

TEST(Cascade, DropStartKeepsTheLastFrames) {
  const LocomotionModel m = test::tiny_model();
  InitialStates x0;
  for (std::size_t k = 0; k < kSubModelCount; ++k)
    x0.x0[k] = Eigen::VectorXd::Zero(m.models[k].model.states());
  const PelvisTrajectory t{test::straight_path(12, 0, 1.1, 0.9), Eigen::VectorXd::Zero(12)};
  const Walk w = run_cascade(m, t, x0);
  const Walk d = drop_start(w, 4);
  ASSERT_EQ(d.frames(), 8);
  EXPECT_EQ(d.pelvis_rotation, w.pelvis_rotation.rightCols(8));
  for (Chain c : kAllChains) EXPECT_EQ(d.chains[c], w.chains[c].rightCols(8));
  InitialStates bad = x0;
  bad.x0[0] = Eigen::VectorXd::Zero(5);
  EXPECT_THROW(check_initial_states(m, bad), std::invalid_argument);
}

}  // namespace
}  // namespace locoid
