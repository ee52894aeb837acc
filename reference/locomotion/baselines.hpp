/// @file
/// The two trivial answers `locoid eval` prints beside the model, so a reader can see whether
/// the model beats them: the mean pose of the training set, and the training trial nearest in
/// speed replayed in phase. Both move along the evaluated capture's own pelvis trajectory.
#pragma once

#include <Eigen/Core>
#include <string>

#include "reference/locomotion/cascade.hpp"
#include "reference/locomotion/locomotion_model.hpp"

namespace locoid {

/// Every frame at the training mean: the pelvis rotation (without heading) and every chain
/// joint at its sub-model's output operating point y_mean.
Walk mean_pose_walk(const LocomotionModel& model,
                    const Eigen::Matrix3Xd& pelvis_position,
                    const Eigen::VectorXd& heading_rad);

/// The training trial whose speed is nearest `speed_m_s`, replayed from the frame offset that
/// best correlates its zig-zag (lateral and vertical X_tilde, the gait phase the pelvis shows)
/// with the capture's `zigzag_local`; past its end it loops back by whole strides
/// (2 / step frequency). `trial_name` receives the trial's name.
Walk nearest_trial_walk(const LocomotionModel& model,
                        const Eigen::Matrix3Xd& pelvis_position,
                        const Eigen::VectorXd& heading_rad,
                        const Eigen::Matrix3Xd& zigzag_local,
                        double speed_m_s,
                        std::string* trial_name = nullptr);

}  // namespace locoid
