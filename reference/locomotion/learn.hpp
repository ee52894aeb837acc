/// @file
/// Learning the locomotion model from motion captures (Suleiman et al., section IV;
/// ../shared/DESIGN.md 2.6): the preprocessing split and its output-only model, PS and S1..S5, each
/// identified by multi-dataset PO-MOESP over all captures (one experiment per capture).
#pragma once

#include <array>
#include <string>
#include <vector>

#include "reference/ident/communicator.hpp"
#include "reference/locomotion/gait_signals.hpp"
#include "reference/locomotion/locomotion_model.hpp"

namespace locoid {

/// One training capture.
struct Capture {
  std::string name;  ///< for messages and the baselines (e.g. the file name)
  Skeleton skeleton;
  Motion motion;
};

/// The frame rate the locomotion models run at unless asked otherwise: 30 fps. Why one rate:
/// the block rows (s = 2n), the rho bound of the state memory and the warm-up stride are counted
/// in frames and were chosen at 30 fps (the Bandai walks' rate, the paper's); at 120 fps s = 20
/// spans 0.17 s of a 1.1 s gait cycle instead of 0.67 s, and the procedural 120 fps walks gave a
/// zig-zag model with rho 1.05 and stance feet sliding at 15 cm/s (docs/locomotion.md, "Frame
/// rate"). Captures at other rates are resampled to it; `walk --fps` resamples the output.
inline constexpr double kModelFrameTimeS = 1.0 / 30.0;
/// Frame times that differ by less than this are one rate (BVH files print 7 digits:
/// 0.0333333 for 30 fps).
inline constexpr double kFrameTimeToleranceS = 1e-6;

struct LearnOptions {
  /// preprocessing, PS, S1..S5 (the paper's orders by default).
  std::array<Eigen::Index, kSubModelCount> orders = kPaperOrders;
  /// Block rows s per sub-model; 0 takes identify's default (s = 2n).
  std::array<Eigen::Index, kSubModelCount> block_rows = {0, 0, 0, 0, 0, 0, 0};
  /// Resample every capture to this frame time first (0 keeps the captures' own, which must
  /// then agree).
  double frame_time_s = kModelFrameTimeS;
  /// PS and S1..S5 are identified with rho(A) <= exp(-frame time / state_memory_s): their free
  /// response decays by e within this time (0.15 s: rho <= 0.80 at 30 fps). Why: with the
  /// stability step's usual margin (rho up to 0.999) the marginally stable modes replay each
  /// training capture's periodic gait from its own initial state, and the identified models all
  /// but ignore their input (on the Bandai walks, started from x0 = 0 they stay near the mean
  /// pose, from another trial's x0 they are off by 30-100 degrees). A short memory makes the gait
  /// follow the pelvis, as the cascade intends (docs/locomotion.md has the measurements).
  double state_memory_s = 0.15;
  /// Train S1..S3 on PS's simulated pelvis rotation and S4, S5 on S3's simulated lower neck
  /// (each from its trial's identified x0) instead of the captured ones: the inputs the cascade
  /// gives them in synthesis. Why: the captured pelvis rotations of a gait fill only a thin
  /// periodic subset of R^3, the chain models' gain off it is unconstrained, and PS's small
  /// errors land there (procedural trials: 1.1 degrees of pelvis error became 30 degrees in the
  /// legs). false gives the paper's training on the captured signals.
  bool cascade_training = true;
};

/// Throws std::invalid_argument ("<who>: ...", expected/got/hint) unless `got` has the joints
/// (names, parents, channels) of `expected`, the skeleton of `expected_name`.
void check_same_layout(const Skeleton& expected,
                       const std::string& expected_name,
                       const Skeleton& got,
                       const std::string& who);

/// Mean horizontal speed (m/s) along a path (3 x N, world metres) sampled every frame_time_s:
/// its XZ length over its duration (0 for fewer than 2 points).
double mean_horizontal_speed(const Eigen::Matrix3Xd& path, double frame_time_s);

/// A capture's signals as the model sees them: its layout checked against the model's
/// skeleton, resampled to the model's frame time if needed, and extract_gait_signals with the
/// model's units and cutoff. The resampled motion is returned through `resampled` if not null.
GaitSignals model_signals(const LocomotionModel& model,
                          const Capture& capture,
                          Motion* resampled = nullptr);

/// The input and output signals of each sub-model for one capture (its experiment in the
/// multi-dataset identification), in SubModelId order; see learn_locomotion.
std::array<Experiment, kSubModelCount> sub_model_experiments(const GaitSignals& signals,
                                                             int lower_neck,
                                                             double frame_time_s);

/// Learns the model.
///  1. Every capture is resampled (options.frame_time_s) and must have the first capture's
///     skeleton layout (joint names, parents, channels) and frame time.
///  2. The chains and the length unit come from the first capture (assign_chains,
///     estimate_units); check_drivable must pass.
///  3. The step frequency is the dominant frequency in [1, 3.5] Hz of all pelvis heights; the
///     preprocessing cutoff is kCutoffPerStepFrequency of it.
///  4. Signals (extract_gait_signals) and the seven identifications, each with the operating
///     point removed and stored, stability enforced for PS and S1..S5 (identify's default for
///     m >= 1; the output-only model is left as identified, eq. 20):
///       preprocessing: y = X_tilde in the heading frame (m = 0);
///       PS: u = pelvis velocity in the heading frame and height, y = pelvis exp-map without
///       heading; S1, S2, S3: u = the pelvis exp-map, y = the exp-maps of the legs and the spine;
///       S4, S5: u = the lower-neck exp-map (an output of S3), y = the exp-maps of the arms.
/// Throws std::invalid_argument (naming the capture) for no captures, mismatched layouts or frame
/// times, a skeleton that cannot be driven, a capture that does not walk, or captures too short
/// for the block rows.
LocomotionModel learn_locomotion(const std::vector<Capture>& captures, const LearnOptions& options);

/// The same on the ranks of `comm` (`mpirun -np P locoid learn`, docs/scale.md): every rank
/// gets the same captures, the sub-models of each step of the cascade (preprocessing and PS; S1,
/// S2 and S3; S4 and S5) are split between the ranks by their cost, and every rank returns the
/// model one process makes (each sub-model identified by one rank as one process would, then
/// shared). An error of a rank's identification is thrown on every rank.
LocomotionModel learn_locomotion(const std::vector<Capture>& captures,
                                 const LearnOptions& options,
                                 Communicator& comm);

}  // namespace locoid
