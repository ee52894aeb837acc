/// @file
/// The learned locomotion model (Suleiman et al., sections II-C and IV; ../shared/DESIGN.md 2.6):
/// the skeleton it drives, the preprocessing output-only model of the zig-zags, PS and the five
/// chain models S1..S5, with their operating points, and what the evaluation baselines need
/// from the training captures.
#pragma once

#include <Eigen/Core>
#include <array>
#include <limits>
#include <string>
#include <vector>

#include "reference/enum_names.hpp"
#include "reference/ident/identify.hpp"
#include "reference/locomotion/gait_signals.hpp"
#include "reference/locomotion/tuning.hpp"
#include "reference/skeleton/chains.hpp"
#include "reference/skeleton/skeleton.hpp"

namespace locoid {

/// The seven sub-models, in the order of the --orders list.
enum class SubModelId { kPreprocessing = 0, kPs = 1, kS1 = 2, kS2 = 3, kS3 = 4, kS4 = 5, kS5 = 6 };
inline constexpr std::size_t kSubModelCount = 7;
/// The one spelling of each sub-model: the model file's group names, the CLI's output, messages.
constexpr std::array<EnumName<SubModelId>, kSubModelCount> enum_names(SubModelId) {
  return {{{SubModelId::kPreprocessing, "preprocessing"},
           {SubModelId::kPs, "ps"},
           {SubModelId::kS1, "s1"},
           {SubModelId::kS2, "s2"},
           {SubModelId::kS3, "s3"},
           {SubModelId::kS4, "s4"},
           {SubModelId::kS5, "s5"}}};
}
/// "preprocessing", "ps", "s1", ..., "s5".
inline const char* to_string(SubModelId id) { return enum_name(id); }
/// The paper's orders: preprocessing 10, PS 10, S1 15, S2 15, S3 10, S4 10, S5 10.
inline constexpr std::array<Eigen::Index, kSubModelCount> kPaperOrders = {
    10, 10, 15, 15, 10, 10, 10};

/// One identified sub-model: y - y_mean = G(u - u_mean).
struct SubModel {
  StateSpaceModel model;
  OperatingPoint operating_point;   ///< u_mean (m) and y_mean (p), removed before identification
  std::vector<Eigen::VectorXd> x0;  ///< one initial state per training trial
  Eigen::VectorXd singular_values;
  Eigen::Index block_rows = 0;  ///< s used (eq. 16 needs s frames of a start clip)
  /// The leading principal outputs it was identified on (principal_outputs.hpp); 0: every output.
  Eigen::Index principal_outputs = 0;
  std::string status = "success";
  std::string message;
};

/// What the baselines need from one training capture (all sampled at the model's frame time).
struct TrainingTrial {
  std::string name;      ///< the capture's file name
  double speed_m_s = 0;  ///< mean horizontal speed of the smooth pelvis path X_bar
  /// The walking part of its capture (walking_part.hpp) the signals below hold: its first frame
  /// and the capture's whole length, in frames at the model's frame time. A capture's parts are
  /// consecutive trials of one name.
  int first_frame = 0;
  int capture_frames = 0;
  Eigen::Matrix3Xd zigzag_local;     ///< X_tilde in the heading frame (phase alignment)
  Eigen::Matrix3Xd pelvis_rotation;  ///< exp-map without heading
  ChainSignals chains;               ///< exp-maps of the chain joints

  Eigen::Index frames() const { return zigzag_local.cols(); }
};

struct LocomotionModel {
  Skeleton skeleton;        ///< the training captures' skeleton (file units)
  ChainAssignment chains;   ///< pelvis and five chains (dropped joints follow template_frame)
  double frame_time_s = 0;  ///< of every signal and of synthesized motion
  double meters_per_unit = 1;
  std::string unit = "m";          ///< the unit name estimate_units chose
  Eigen::VectorXd template_frame;  ///< mean channel values over all training frames
  double step_frequency_hz = 0;    ///< estimated from the pelvis bob of the training captures
  double cutoff_hz = 0;            ///< of the preprocessing low-pass: step_frequency_hz / 4
  double pelvis_height_m = 0;      ///< mean height of X_bar (artificial paths are at this height)
  double mean_speed_m_s = 0;       ///< mean of the trials' speeds (default --speed)
  int lower_neck = -1;             ///< position of the lower neck in the spine chain
  /// The floor the toe joints stand on (Y, metres; training_floor_m at learn time): foot_lock
  /// keeps the feet on it and the metrics judge the walks against it.
  double floor_m = 0;
  /// A stance toe's height above floor_m (metres; training_feet at learn time): foot_lock holds
  /// a contact's toe there.
  double stance_height_m = 0;
  /// A swing toe's height above floor_m over its swing (metres, kSwingProfileBins phases;
  /// training_feet at learn time): foot_lock lifts a lower swing toe to it. Empty: no
  /// lift.
  Eigen::VectorXd swing_height_m;
  /// Every tuning value learn used (and walk uses unless `walk --tune` overrides one).
  LocomotionTuning tuning;
  /// PS's feedthrough from the turn inputs (turn_response.hpp): pelvis rotation += G [omega; v
  /// omega]. Zero: the paper's PS, which walks a curve like a line.
  Eigen::Matrix<double, 3, 2> turn_gain = Eigen::Matrix<double, 3, 2>::Zero();
  /// The turn inputs' training range: G sees them clamped to +-this (clamp_turn_inputs).
  /// Infinite: unclamped (model files written before the limit).
  Eigen::Vector2d turn_input_limit =
      Eigen::Vector2d::Constant(std::numeric_limits<double>::infinity());
  /// The largest |G u| per row on the training (turn_response_limit): G's response is clamped to
  /// +-this. Infinite: unclamped (model files written before the limit).
  Eigen::Vector3d turn_response_limit =
      Eigen::Vector3d::Constant(std::numeric_limits<double>::infinity());
  std::array<SubModel, kSubModelCount> models;
  std::vector<TrainingTrial> trials;

  const SubModel& sub(SubModelId id) const { return models[static_cast<std::size_t>(id)]; }
  SubModel& sub(SubModelId id) { return models[static_cast<std::size_t>(id)]; }
};

/// Bins of the swing profile (LocomotionModel::swing_height_m): the swing from one contact's end
/// (phase 0) to the next contact's start (phase 1) in this many equal parts, each sampled at its
/// middle.
inline constexpr Eigen::Index kSwingProfileBins = 16;

/// The cutoff of the preprocessing filter relative to the step frequency: a quarter of it, i.e.
/// half the stride frequency. The lateral zig-zag is at the stride frequency (one sway per
/// gait cycle) and the bob at the step frequency; at twice the cutoff the forward-backward
/// Butterworth passes 1 / (1 + 2^8) = 0.4 %, so X_bar keeps no zig-zag while turns slower than
/// about two strides stay in it.
inline constexpr double kCutoffPerStepFrequency = 0.25;

/// Frames of one stride (two steps) at the model's step frequency, at least 1.
Eigen::Index stride_frames(const LocomotionModel& model);

/// Checks the whole model for consistency (shapes of every sub-model against the skeleton and
/// chains by the cascade table, operating points, x0 per trial, finite values, positive frame
/// time and units, a finite floor, valid tuning).
/// Throws std::invalid_argument naming the field, what was expected and what was found.
void validate_locomotion_model(const LocomotionModel& model);

}  // namespace locoid
