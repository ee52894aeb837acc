/// @file
/// Every tuning value of the locomotion pipeline in one recorded struct: what `learn` used is
/// written into the model file (docs/file_formats.md, "/tuning"), so a walk can be reproduced,
/// and a user can set any value by name (`locoid learn|walk --tune NAME=VALUE`). Each value says
/// its unit, why it is what it is, and the data it was set on ("Bandai": the 10 walks of
/// ../shared/data/mocap/bandai_namco_dataset2 at 30 fps; "procedural": `locoid synth walk`).
/// Values that are not choices (a Butterworth's poles, a quadrature's nodes) are not here.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "reference/locomotion/gait_oscillator.hpp"

namespace locoid {

/// Rates of the gait, estimated at learn time.
struct GaitTuning {
  /// Hz. The band in which the step frequency is searched in the pelvis bob's periodogram:
  /// walking steps at about 1.6-2.2 Hz, well inside (general; checked on Bandai and procedural).
  double step_band_min_hz = 1.0;
  double step_band_max_hz = 3.5;
  /// The preprocessing low-pass cutoff per step frequency: half the stride frequency, so X_bar
  /// keeps no zig-zag (the forward-backward Butterworth passes 0.4 % at twice the cutoff) while
  /// turns slower than about two strides stay in it (general).
  double cutoff_per_step_frequency = 0.25;
  /// s. PS and S1..S5 are identified with rho(A) <= exp(-frame time / state_memory_s): a short
  /// memory makes the gait follow the pelvis instead of replaying each trial from its x0 (set on
  /// Bandai: docs/locomotion.md, "State memory").
  double state_memory_s = 0.15;
};

/// The turn response (turn_response.hpp).
struct TurnTuning {
  /// Share of the training's turning each direction must hold for G to be fitted (set on the
  /// Bandai leave-one-out: one turn of each direction).
  double balance = 0.2;
  /// Share of PS's slow residual variance a row of G must explain to be kept (set between chance,
  /// procedural without a turn response 23 %, and the smallest real one, Bandai 48 %).
  double min_explained = 0.3;
  /// The excitation test: G is fitted only where the training turns, each way, for at least
  /// min_turn_s at min_turn_rate_rad_s or faster (the low-passed heading rate). 0.17 rad/s is the
  /// gait metrics' 10 deg/s turn (a 2 m radius at 1.1 m/s turns at 0.55); straight walks' heading
  /// wobbles below it (Bandai straight walks: at most 0.12 rad/s after the low-pass), and a
  /// second of it is a stride of turning, not a wobble.
  double min_turn_rate_rad_s = 0.17;
  double min_turn_s = 1.0;
};

/// The sustained zig-zag oscillator (gait_oscillator.hpp, zigzag.hpp).
struct OscillatorTuning {
  /// Step frequency grows as speed^exponent (Grieve 1968; Kuo 2001): general, not fitted.
  double step_frequency_speed_exponent = kStepFrequencySpeedExponent;
  /// The band, relative to the model's step frequency, in which the nearest trial's own step
  /// frequency is searched, and the coarse and fine grid steps (set on procedural, seed 5: fitted
  /// ratios 0.80-1.00; the residual's basin is about 1 / strides wide).
  double trial_ratio_min = 0.7;
  double trial_ratio_max = 1.4;
  double trial_ratio_coarse_step = 0.02;
  double trial_ratio_fine_step = 0.0025;
};

/// The cascade's warm-up on a past before the first frame (warmup_past.hpp).
struct WarmupTuning {
  /// Strides of warm-up along an artificial path and behind a captured pelvis (set on the
  /// Bandai leave-one-out: one stride left a 17.9 degree start transient behind a pelvis).
  double path_strides = 1;
  double pelvis_strides = 2;
  /// The lags at which a captured pelvis is searched for its own stride, in model strides:
  /// cadence varies by about 10 % between normal walks and 30 % over 0.7-1.8 m/s (general).
  double shortest_lag_strides = 0.7;
  double longest_lag_strides = 1.4;
  /// s. A capture whose pelvis moves slower than kHeadingMinSpeed (gait_signals.hpp) over this
  /// start window starts at rest (set on Bandai walk 001, which starts at rest).
  double start_window_s = 0.1;
};

/// What check_walk accepts (walk_check.hpp).
struct WalkCheckTuning {
  /// m. How far the pelvis may stray horizontally from its smooth path: the zig-zag is a few
  /// centimetres, a diverging oscillator metres (general).
  double pelvis_path_tolerance_m = 0.5;
  /// rad. The least margin beyond an exp-map channel's training range (20 degrees; the margin
  /// is max(half the range, this); set on Bandai and procedural).
  double training_range_margin_rad = 0.35;
};

/// The foot-contact cleanup (contacts.hpp, foot_lock.hpp; docs/locomotion.md gives the
/// measurements behind each value, all on the Bandai model at 30 fps unless said).
struct FootLockTuning {
  /// m. A toe joint is in contact while within this of the floor ... (the metrics' 5 cm)
  double contact_height_m = 0.05;
  /// ... and slower than this fraction of the walking speed (0.8 moved a replayed capture's
  /// joint-angle error by 0.62 degrees, 0.6 by 0.45).
  double contact_speed_fraction = 0.6;
  /// A toe on the floor (within floor_contact_height_m) stays in contact after the contact
  /// proper, up to floor_contact_speed_fraction of the walking speed, for at most
  /// max_floor_extension_s (s): the slow model's stance toe slides forward before it lifts.
  double floor_contact_height_m = 0.01;
  double floor_contact_speed_fraction = 1.0;
  double max_floor_extension_s = 0.13;
  /// No flight phase: where neither foot is in contact while one swings faster than this
  /// fraction of the walking speed, the slower one within contact height supports (set on the
  /// held-out Bandai turns) ...
  double support_swing_speed_fraction = 1.5;
  /// ... as it does while it is slower than this fraction of the walking speed: a toe slower
  /// than the body is not swinging (a swing toe moves at 2-3x the walking speed on average).
  /// The models of the youthful and the active Bandai walks slide their raw stance toes at
  /// 0.6-1.0x the walking speed: at 0.6 alone their stance toes were never held (15 cm/s).
  double support_speed_fraction = 1.0;
  double min_contact_s = 0.15;  ///< s; shorter contacts are dropped (a swing foot passing low)
  double max_gap_s = 0.1;       ///< s; shorter gaps inside a contact are filled
  double blend_s = 0.12;        ///< s; the foot eases into / out of its lock over this time
  /// A swing toe lower than the training captures' swing toes at the same phase of the swing
  /// (LocomotionModel::swing_height_m) is lifted to this share of their height: 1 walks with the
  /// captures' clearance, 0 leaves the raw swing.
  double swing_lift = 1.0;
  /// 0 carries the ankle with a moved toe, 1 keeps the ankle (the foot turns about the toe);
  /// 0.3 adds the least joint-angle error to replayed captures (0.34 degrees against 0.49 at 0).
  double toe_pivot = 0.3;
  /// The floor is this percentile of the training toe heights (the lowest stance toes; at 0.25
  /// lifting half the stance frames cost 0.14 degrees).
  double floor_percentile = 0.05;
  /// Halvings with which a lock that leaves the training range yields (1/256 of the correction:
  /// under a millimetre; general).
  double yield_bisections = 8;
};

struct LocomotionTuning {
  GaitTuning gait;
  TurnTuning turn;
  OscillatorTuning oscillator;
  WarmupTuning warmup;
  WalkCheckTuning walk_check;
  FootLockTuning foot_lock;
};

/// When a value takes effect: at learn time (recorded in the model; `walk` cannot change what it
/// made) or at walk time (`walk --tune` may override the recorded value).
enum class TuningStage { kLearn, kWalk };

/// One value's name ("foot_lock.contact_height_m"), unit, stage and valid range (lo < v <= hi;
/// lo_closed: lo <= v).
struct TuningField {
  std::string_view name;
  std::string_view unit;
  TuningStage stage;
  double lo, hi;
  bool lo_closed;
  double& (*value)(LocomotionTuning&);
};

/// Every value, in the order of the struct.
const std::vector<TuningField>& tuning_fields();

/// The field of that name, or null.
const TuningField* find_tuning_field(std::string_view name);

/// "" when every value is finite and in its range and each band's ends are ordered, else the
/// first problem as one line: "tuning foot_lock.contact_height_m: expected ... m, got ...".
std::string tuning_error(const LocomotionTuning& tuning);

/// Throws std::invalid_argument("<who>: <tuning_error>") unless tuning_error is "".
void validate_tuning(const LocomotionTuning& tuning, const std::string& who);

/// Applies "NAME=VALUE" settings in order; only fields of `allowed` stages (walk: kWalk alone).
/// Throws std::invalid_argument ("<who>: --tune ...: expected ..., got ... (hint: ...)") for an
/// unknown name, a value that is not a number, a value of another stage or an invalid result.
void apply_tuning(LocomotionTuning& tuning,
                  const std::vector<std::string>& settings,
                  bool walk_stage_only,
                  const std::string& who);

}  // namespace locoid
