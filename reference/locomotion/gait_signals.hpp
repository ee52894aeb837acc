/// @file
/// The signals of the locomotion model (Suleiman et al., sections II-C and IV) and the way back:
/// a motion on a skeleton with its pelvis and five chains becomes the pelvis path, its heading,
/// the pelvis rotation without heading and the exp-maps of every chain joint; and such signals
/// become a motion (BVH channels) again.
///
/// Frames: world is the BVH convention (+Y up, ground XZ), metres. The heading frame at frame t
/// is R_y(theta_t), the rotation about +Y that turns the rest pose's forward +Z onto the
/// direction of travel of the smooth path X_bar; in it x is the character's left, y up, z
/// forward. Expressing the zig-zags, the pelvis velocity and the pelvis rotation in this frame
/// makes them independent of where and which way the character walks.
#pragma once

#include <Eigen/Core>
#include <array>

#include "reference/locomotion/capture.hpp"
#include "reference/skeleton/chains.hpp"
#include "reference/skeleton/skeleton.hpp"

namespace locoid {

/// R_y(theta): the heading frame's rotation (world_R_heading).
Eigen::Matrix3d heading_rotation(double theta_rad);

/// X = X_bar + X_tilde (the preprocessing split of section IV).
struct PathSplit {
  Eigen::Matrix3Xd smooth;        ///< X_bar, world metres (zero-phase low-pass of X)
  Eigen::VectorXd heading_rad;    ///< theta_t from X_bar's tangent, unwrapped
  Eigen::Matrix3Xd zigzag_local;  ///< R_y(theta_t)^T X_tilde_t (left, up, forward), metres
};

/// Below this horizontal speed of X_bar (m/s) its tangent is not trusted: the heading is held
/// from the nearest frame that moves faster (a capture that starts or ends standing).
inline constexpr double kHeadingMinSpeed = 0.1;

/// Splits a pelvis path (3 x N, world metres) with zero_phase_lowpass at cutoff_hz; the tangent
/// is by central differences. Throws std::invalid_argument (with `who` in the message) if X_bar
/// never moves faster than kHeadingMinSpeed.
PathSplit split_pelvis_path(const Eigen::Matrix3Xd& X,
                            double cutoff_hz,
                            double frame_time_s,
                            const std::string& who);

/// The inputs of PS: the pelvis velocity in the heading frame (left, up, forward; m/s, central
/// differences, one-sided at the ends) and the pelvis height (m): 4 x N. Neither depends on
/// where the character is or which way it walks.
Eigen::MatrixXd pelvis_motion_inputs(const Eigen::Matrix3Xd& X,
                                     const Eigen::VectorXd& heading_rad,
                                     double frame_time_s);

/// The pelvis rotation with the heading removed: log(R_y(theta_t)^T world_R_pelvis), 3 x N.
/// And its inverse, world_R_pelvis = R_y(theta) exp(v).
Eigen::Quaterniond pelvis_world_rotation(double theta_rad, const Eigen::Vector3d& exp_map);

/// Per chain: 3 rows per joint (the exp-map of its local rotation), one column per frame.
using ChainSignals = PerChain<Eigen::MatrixXd>;

/// All signals of one capture.
struct GaitSignals {
  Eigen::Matrix3Xd pelvis_position;  ///< X, world metres
  PathSplit path;
  Eigen::Matrix3Xd pelvis_rotation;  ///< exp-map without heading (3 x N), continuous
  ChainSignals chains;               ///< continuous
};

/// Index, within the spine chain, of the lower neck: the spine joint whose parent is the joint
/// the arms branch from (S4 and S5 are driven by its rotation). Throws std::invalid_argument
/// if there is none.
int lower_neck_position(const Skeleton& skeleton, const ChainAssignment& chains);

/// Checks that the skeleton can be driven: the pelvis has X/Y/Z position channels and three
/// distinct rotation axes, and every chain joint has three distinct rotation axes. Throws
/// std::invalid_argument (`who` first, expected/got/hint) otherwise.
void check_drivable(const Skeleton& skeleton,
                    const ChainAssignment& chains,
                    const std::string& who);

/// Exp-maps that choose the branch of each signal's first frame: a rotation near pi has two
/// exp-maps of nearly opposite direction, and captures that start on different sides of it
/// would give the linear models signals far apart for the same pose.
struct ExpMapReference {
  Eigen::Vector3d pelvis = Eigen::Vector3d::Zero();
  PerChain<Eigen::VectorXd> chains;  ///< 3 entries per chain joint
};

/// The signals of a motion. Every rotation goes through make_sign_continuous and
/// exp_map_series (reference/rotation/series.hpp), so the exp-maps have no sign flips and no
/// 2 pi jumps; with a `reference`, each signal's first frame is then moved to its 2 pi-equivalent
/// nearest the reference (unwrap_exp_map) and the rest unwrapped from there. Positions are
/// scaled by meters_per_unit.
GaitSignals extract_gait_signals(const PreparedCapture& capture,
                                 const ChainAssignment& chains,
                                 double meters_per_unit,
                                 double cutoff_hz,
                                 const std::string& who,
                                 const ExpMapReference* reference = nullptr);
/// The same on a motion whose pelvis is not posed yet.
GaitSignals extract_gait_signals(const Skeleton& skeleton,
                                 const ChainAssignment& chains,
                                 const Motion& motion,
                                 double meters_per_unit,
                                 double cutoff_hz,
                                 const std::string& who,
                                 const ExpMapReference* reference = nullptr);

/// The inverse: a motion whose frames start as `template_frame` (channel values for the joints
/// the model does not drive, e.g. a static root or fingers) with the pelvis position and
/// rotation (heading + pelvis_rotation) and every chain joint's rotation written in the joint's
/// own Euler order, branch closest to the previous frame (continuous curves). The pelvis path
/// comes from `pelvis_position` and `heading_rad`; `path.smooth` and `path.zigzag_local` are not
/// used. Precondition: check_drivable passed.
Motion compose_motion(const Skeleton& skeleton,
                      const ChainAssignment& chains,
                      const Eigen::VectorXd& template_frame,
                      double meters_per_unit,
                      double frame_time_s,
                      const Eigen::Matrix3Xd& pelvis_position,
                      const Eigen::VectorXd& heading_rad,
                      const Eigen::Matrix3Xd& pelvis_rotation,
                      const ChainSignals& chain_signals);

}  // namespace locoid
