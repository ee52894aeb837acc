#include "reference/locomotion/baselines.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace locoid {

Walk mean_pose_walk(const LocomotionModel& model,
                    const Eigen::Matrix3Xd& pelvis_position,
                    const Eigen::VectorXd& heading_rad) {
  const Eigen::Index N = pelvis_position.cols();
  Walk w;
  w.pelvis_position = pelvis_position;
  w.heading_rad = heading_rad;
  w.pelvis_rotation = model.sub(SubModelId::kPs).operating_point.y_mean.replicate(1, N);
  for (std::size_t c = 0; c < 5; ++c)
    w.chains[c] = model.models[static_cast<std::size_t>(SubModelId::kS1) + c]
                      .operating_point.y_mean.replicate(1, N);
  return w;
}

Walk nearest_trial_walk(const LocomotionModel& model,
                        const Eigen::Matrix3Xd& pelvis_position,
                        const Eigen::VectorXd& heading_rad,
                        const Eigen::Matrix3Xd& zigzag_local,
                        double speed_m_s,
                        std::string* trial_name) {
  std::size_t index = 0;
  nearest_trial_initial_states(model, speed_m_s, &index);
  const TrainingTrial& trial = model.trials[index];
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
  for (std::size_t c = 0; c < 5; ++c) w.chains[c].resize(trial.chains[c].rows(), N);
  for (Eigen::Index t = 0; t < N; ++t) {
    Eigen::Index j = best_k + t;
    if (j >= M) {
      const Eigen::Index back = stride * ((j - M) / stride + 1);
      j = std::max<Eigen::Index>(0, j - back);  // 0 only for a trial shorter than a stride
    }
    w.pelvis_rotation.col(t) = trial.pelvis_rotation.col(j);
    for (std::size_t c = 0; c < 5; ++c) w.chains[c].col(t) = trial.chains[c].col(j);
  }
  return w;
}

}  // namespace locoid
