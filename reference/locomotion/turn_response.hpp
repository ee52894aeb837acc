/// @file
/// How the pelvis turns into a curve and leans into it. PS's inputs (the pelvis velocity in the
/// heading frame and its height) are the same on an arc as on a line, so PS alone walks a curve
/// like a line. The turn response adds a direct feedthrough from two turn inputs to PS's output:
/// pelvis rotation += G [omega; v omega], omega the heading rate (rad/s) and v omega the
/// centripetal acceleration (m/s^2, v the forward speed), G (3 x 2) fitted by least squares to
/// what PS leaves unexplained in the training captures. It is PS's D matrix for two more inputs,
/// identified after A, B, C by a second least-squares stage: a dynamic response to them was tried
/// first (the turn rate as a fifth PS input) and the training captures (two turns in ten walks)
/// excited it too little: the arcs were refused as diverging (docs/locomotion.md, "Turns").
#pragma once

#include <Eigen/Core>
#include <array>
#include <vector>

#include "reference/locomotion/locomotion_model.hpp"
#include "reference/locomotion/tuning.hpp"

namespace locoid {

/// The turn inputs, 2 x N: the heading rate by central differences of heading_rad (one-sided at
/// the ends, each difference wrapped into (-pi, pi]), and it times the forward speed, row 2 of
/// `ps_inputs` (pelvis_motion_inputs: 4 x N).
Eigen::MatrixXd turn_inputs(const Eigen::MatrixXd& ps_inputs,
                            const Eigen::VectorXd& heading_rad,
                            double frame_time_s);

/// The largest |omega| and |v omega| over the training trials' turn inputs (2 x N_j each): the
/// range G was fitted on.
Eigen::Vector2d turn_input_limit(const std::vector<Eigen::MatrixXd>& inputs);

/// `inputs` (2 x N) with each row clamped to [-limit, limit]. Why: G is a linear fit to turns of
/// the training's range, and beyond it an extrapolation. Measured on the Bandai model (training
/// up to 1.24 rad/s and 1.59 m/s^2): unclamped, the 180 deg arc of radius 1 m at 1.6 m/s (omega
/// 1.6 rad/s, v omega 2.6 m/s^2) was refused as diverging at its first frame, and walked when G
/// was zero; clamped, it walks with the pelvis 7.8 degrees into the turn.
Eigen::MatrixXd clamp_turn_inputs(const Eigen::MatrixXd& inputs, const Eigen::Vector2d& limit);

/// G minimizing sum_j ||residual_j - G inputs_j||_F^2 over the trials (residual_j 3 x N_j,
/// inputs_j 2 x N_j, frames of frame_time_s). Zero when the training does not turn each way for
/// tuning.min_turn_s at tuning.min_turn_rate_rad_s (the excitation test: straight walks' heading
/// wobble fitted as a turn gave a pitch row of [-26.2, +27.0], which asked every curve for about
/// 1 rad of pelvis pitch), when the inputs do not excite both regressors (their Gram matrix has a
/// reciprocal condition number below 1e-8) or when one turn
/// direction holds less than tuning.balance of the turning (sum of omega^2); a row that
/// explains less than tuning.min_explained of the residual's variance (its coefficient of
/// determination) is zero. Throws std::invalid_argument for mismatched shapes.
///
/// Why the balance: learned from turns of one direction only G is an extrapolation to the
/// other, and measured as one: leave-one-out on the Bandai walks (one turn of each direction),
/// a model whose training had only the left turn scored the held-out right turn 8.12 degrees
/// with it and 7.62 without (left turn held out: 8.38 against 7.25). Why the explained share:
/// a walker without a turn response of its own still gives a G, fitted to chance correlations,
/// and it made the walks worse. Measured (`locoid learn` on `locoid synth walk --trials 8 --seed
/// 11 --fps 30` and on the Bandai walks), rows pitch / yaw / roll: the procedural walker with
/// its turn response turned off 1 / 23 / 3 %, with it 1 / 57 / 35 %, the Bandai walks 48 / 52 /
/// 57 %. The bound sits between chance and the smallest real response.
Eigen::Matrix<double, 3, 2> fit_turn_gain(const std::vector<Eigen::MatrixXd>& residuals,
                                          const std::vector<Eigen::MatrixXd>& inputs,
                                          double frame_time_s,
                                          const TurnTuning& tuning = {});

/// The largest |G u| of each row (pitch, yaw, roll; radians) over the training trials' turn
/// inputs: the response the training showed. Synthesis clamps G's response to it
/// (clamp_turn_response), so that no curve asks the pelvis to turn further than a captured turn
/// did: clamping the two inputs each to its range is not enough, because a combination of
/// inputs the training never showed (a fast tight turn) can add up their terms.
Eigen::Vector3d turn_response_limit(const Eigen::Matrix<double, 3, 2>& gain,
                                    const std::vector<Eigen::MatrixXd>& inputs);

/// `response` (3 x N) with each row clamped to [-limit, limit].
Eigen::MatrixXd clamp_turn_response(const Eigen::MatrixXd& response, const Eigen::Vector3d& limit);

/// The leg chains' hips turned back by the turn response: each leg's first exp-map row block
/// re-solved so that the hip keeps the world orientation it has under `ps_rotation` (PS alone)
/// when the pelvis turns by `turned_rotation` (PS plus G): L' = M^-1 exp(turned)^-1 exp(ps) M L,
/// M the fixed rotation from the pelvis to the hip's parent (the template frame's). Why: the
/// pelvis and the trunk on it turn into a curve while the legs step along the path; turned
/// with the pelvis, the legs of the procedural model (walker.hpp: its pelvis leads the turn)
/// walked the 90 deg arc of radius 2 m with the knee range at 47 degrees against 63 without G and
/// a stance toe at 72 cm/s. Each result is the 2 pi-equivalent nearest the exp-map it replaces.
void turn_hips_back(const LocomotionModel& model,
                    const Eigen::MatrixXd& ps_rotation,
                    const Eigen::MatrixXd& turned_rotation,
                    ChainSignals& chains);

}  // namespace locoid
