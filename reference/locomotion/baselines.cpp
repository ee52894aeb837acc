#include "reference/locomotion/baselines.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "reference/locomotion/initial_states.hpp"

namespace locoid {

Walk mean_pose_walk(const LocomotionModel& model,
                    const Eigen::Matrix3Xd& pelvis_position,
                    const Eigen::VectorXd& heading_rad) {
  const Eigen::Index N = pelvis_position.cols();
  Walk w;
  w.pelvis_position = pelvis_position;
  w.heading_rad = heading_rad;
  for (const CascadeLink& link : kCascade) {
    const Eigen::MatrixXd mean = model.sub(link.id).operating_point.y_mean.replicate(1, N);
    if (link.output == CascadeOutput::kPelvisRotation) w.pelvis_rotation = mean;
    if (link.output == CascadeOutput::kChain) w.chains[link.chain] = mean;
  }
  return w;
}

Walk nearest_trial_walk(const LocomotionModel& model,
                        const Eigen::Matrix3Xd& pelvis_position,
                        const Eigen::VectorXd& heading_rad,
                        const Eigen::Matrix3Xd& zigzag_local,
                        double speed_m_s,
                        std::string* trial_name) {
  const TrainingTrial& trial = model.trials[nearest_trial(model, speed_m_s)];
  if (trial_name != nullptr) *trial_name = trial.name;
  const Eigen::Index N = pelvis_position.cols(), M = trial.frames();
  // Phase: the offset k maximizing the correlation of the lateral and vertical zig-zags over
  // the overlap (at least half a stride long, so a tiny overlap cannot win by chance).
  const Eigen::Index stride = stride_frames(model);
  Eigen::Index best_k = 0;
  double best = -std::numeric_limits<double>::infinity();
  for (Eigen::Index k = 0; k < M; ++k) {
    const Eigen::Index overlap = std::min(N, M - k);
    if (overlap < std::min<Eigen::Index>(stride / 2 + 1, std::min(N, M))) break;
    const Eigen::MatrixXd a = zigzag_local.topRows(2).leftCols(overlap);
    const Eigen::MatrixXd b = trial.zigzag_local.topRows(2).middleCols(k, overlap);
    const double score = (a.array() * b.array()).sum() / (a.norm() * b.norm() + 1e-12);
    if (score > best) {
      best = score;
      best_k = k;
    }
  }
  Walk w;
  w.pelvis_position = pelvis_position;
  w.heading_rad = heading_rad;
  w.pelvis_rotation.resize(3, N);
  for (Chain c : kAllChains) w.chains[c].resize(trial.chains[c].rows(), N);
  for (Eigen::Index t = 0; t < N; ++t) {
    Eigen::Index j = best_k + t;
    if (j >= M) {
      const Eigen::Index back = stride * ((j - M) / stride + 1);
      j = std::max<Eigen::Index>(0, j - back);  // 0 only for a trial shorter than a stride
    }
    w.pelvis_rotation.col(t) = trial.pelvis_rotation.col(j);
    for (Chain c : kAllChains) w.chains[c].col(t) = trial.chains[c].col(j);
  }
  return w;
}

}  // namespace locoid
