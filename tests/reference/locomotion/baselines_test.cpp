// The evaluation baselines (reference/locomotion/baselines.hpp) on the hand-made model of
// tiny_model.hpp with made-up training trials whose frames are numbered, so the replayed frame
// of the nearest trial can be read off the output.
#include "reference/locomotion/baselines.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "tests/reference/locomotion/tiny_model.hpp"

namespace locoid {
namespace {

constexpr Eigen::Index kTrialFrames = 80;

// The zig-zag phase signal both the capture and the trials carry: lateral at the stride
// frequency, vertical at the step frequency, from frame `start`.
Eigen::Matrix3Xd zigzag(Eigen::Index frames, Eigen::Index start) {
  Eigen::Matrix3Xd z(3, frames);
  for (Eigen::Index t = 0; t < frames; ++t) {
    const double k = static_cast<double>(t + start);
    z.col(t) << 0.04 * std::sin(test::kTinyZigzagRad * k),
        0.02 * std::cos(2 * test::kTinyZigzagRad * k), 0.003 * std::sin(0.37 * k);
  }
  return z;
}

// Trials at 0.9, 1.3 and 1.7 m/s; every signal of trial j at frame f holds 1000 j + f.
LocomotionModel model_with_trials() {
  LocomotionModel m = test::tiny_model();
  for (int j = 0; j < 3; ++j) {
    TrainingTrial trial;
    trial.name = "trial " + std::to_string(j);
    trial.speed_m_s = 0.9 + 0.4 * j;
    trial.zigzag_local = zigzag(kTrialFrames, 0);
    Eigen::RowVectorXd frame_id(kTrialFrames);
    for (Eigen::Index f = 0; f < kTrialFrames; ++f)
      frame_id(f) = 1000.0 * j + static_cast<double>(f);
    trial.pelvis_rotation = frame_id.replicate(3, 1);
    for (std::size_t c = 0; c < 5; ++c)
      trial.chains[kAllChains[c]] = frame_id.replicate(3 * test::kTinyChainJoints[c], 1);
    m.trials.push_back(trial);
    // One identified initial state per trial and sub-model, as a learned model has.
    for (SubModel& sub : m.models) sub.x0.push_back(Eigen::VectorXd::Zero(sub.model.states()));
  }
  return m;
}

TEST(MeanPoseWalk, HoldsEveryOutputAtItsOperatingPoint) {
  const LocomotionModel m = test::tiny_model();
  const Eigen::Matrix3Xd X = test::straight_path(15, 0.2, 1.1, 0.9);
  const Eigen::VectorXd theta = Eigen::VectorXd::Constant(15, 0.2);
  const Walk w = mean_pose_walk(m, X, theta);
  EXPECT_EQ(w.pelvis_position, X);
  EXPECT_EQ(w.heading_rad, theta);
  ASSERT_EQ(w.pelvis_rotation.cols(), 15);
  for (Eigen::Index t = 0; t < 15; ++t) {
    EXPECT_EQ(Eigen::Vector3d(w.pelvis_rotation.col(t)),
              m.sub(SubModelId::kPs).operating_point.y_mean);
    for (Chain c : kAllChains)
      EXPECT_EQ(Eigen::VectorXd(w.chains[c].col(t)), m.sub(chain_model(c)).operating_point.y_mean);
  }
}

TEST(NearestTrialWalk, ReplaysTheNearestTrialInPhase) {
  // The capture's zig-zag is the trials' from frame 23 on: trial 1 (1.3 m/s, nearest 1.35) is
  // replayed from frame 23.
  const LocomotionModel m = model_with_trials();
  const Eigen::Index N = 40, offset = 23;
  const Eigen::Matrix3Xd X = test::straight_path(N, 0, 1.35, 0.9);
  const Eigen::VectorXd theta = Eigen::VectorXd::Zero(N);
  std::string name;
  const Walk w = nearest_trial_walk(m, X, theta, zigzag(N, offset), 1.35, &name);
  EXPECT_EQ(name, "trial 1");
  EXPECT_EQ(w.pelvis_position, X);
  for (Eigen::Index t = 0; t < N; ++t) {
    const double expected = 1000.0 + static_cast<double>(offset + t);
    EXPECT_EQ(w.pelvis_rotation(0, t), expected) << t;
    for (std::size_t c = 0; c < 5; ++c) {
      const Eigen::MatrixXd& chain = w.chains[kAllChains[c]];
      ASSERT_EQ(chain.rows(), 3 * test::kTinyChainJoints[c]);
      EXPECT_EQ(chain(chain.rows() - 1, t), expected) << "chain " << c << " " << t;
    }
  }
}

TEST(NearestTrialWalk, LoopsBackByWholeStridesPastTheTrialsEnd) {
  // A capture longer than the rest of the trial: past frame 79 the replay jumps back by whole
  // strides (stride_frames = 2 / (1.8 Hz * 1/30 s) = 33 frames), keeping the gait phase.
  const LocomotionModel m = model_with_trials();
  const Eigen::Index stride = stride_frames(m);
  ASSERT_EQ(stride, 33);
  const Eigen::Index N = 120, offset = 10;
  const Walk w = nearest_trial_walk(
      m, test::straight_path(N, 0, 0.9, 0.9), Eigen::VectorXd::Zero(N), zigzag(N, offset), 0.9);
  for (Eigen::Index t = 0; t < N; ++t) {
    Eigen::Index j = offset + t;
    while (j >= kTrialFrames) j -= stride;
    EXPECT_EQ(w.pelvis_rotation(0, t), static_cast<double>(j)) << t;
  }
}

}  // namespace
}  // namespace locoid
