/// @file
/// Walking faster or slower than the training captures. The cascade is a linear model fitted to
/// the training's speeds; beyond them it extrapolates, and measured on capture sets it was not
/// developed on that extrapolation is not walking: 13 % below the slowest training walk the
/// Bandai youthful walks' model slid its stance toe at 28 cm/s and swung one foot twice per
/// stride (a limp); 26 % above the fastest the active walks' model had 7 % of the frames with
/// no foot on the floor (docs/locomotion.md, "Speeds beyond the training").
///
/// So beyond the training speeds a path is first walked by the cascade at the asked speed, and
/// kept if it walks (is_walking: the law's alternating feet, each in stance, double support and
/// no flight; the Bandai model extrapolates to 1.6 m/s from 1.25 at the cadence Grieve's law
/// gives), else walked at the nearest training speed and played faster or slower to the asked
/// speed: the stride is the range edge's and the cadence carries the rest. A time warp keeps what
/// makes the walk a walk (planted feet, alternation, double support, no flight: a frame of the
/// warped walk lies between two frames of the cascade's). Its cadence grows as v^1 beyond the range
/// where preferred walking grows as v^0.58 (Grieve 1968; kStepFrequencySpeedExponent): at 1.3x the
/// fastest training speed the warped cadence is 1.3^0.42 = 1.12x what the law gives, its steps that
/// much shorter.
#pragma once

#include <functional>
#include <string>

#include "reference/locomotion/locomotion_model.hpp"
#include "reference/skeleton/skeleton.hpp"

namespace locoid {

/// The training captures' slowest and fastest mean speeds (TrainingTrial::speed_m_s; the model's
/// mean speed for a model without trials).
struct SpeedRange {
  double min_m_s = 0, max_m_s = 0;
};
SpeedRange training_speed_range(const LocomotionModel& model);

/// How a walk at `speed_m_s` is made: the cascade at cascade_speed_m_s (speed_m_s clamped to the
/// training range), each of its frames then lasting time_scale frames (cascade / asked speed; 1
/// within the range).
struct SpeedPlan {
  double cascade_speed_m_s = 0;
  double time_scale = 1;
};
/// Throws std::invalid_argument unless speed_m_s is finite and > 0.
SpeedPlan plan_speed(const LocomotionModel& model, double speed_m_s);

/// How a walk along a path took its speed: by the cascade at it (within the training speeds, or
/// beyond them where its probe walked), or by a time warp of the walk at another speed (beyond
/// the training speeds, the range's edge; within them, where the cascade's own walk at the asked
/// speed does not walk, the training mean, if that walks).
enum class SpeedWalked { kWithinTraining, kCascadeBeyond, kWarped, kWarpedWithin };

struct SpeedChoice {
  SpeedPlan plan;
  SpeedWalked walked = SpeedWalked::kWithinTraining;
};

/// The choice for `speed_m_s`, asking probe_walks(v) (does the straight probe walked by the
/// cascade at v walk: is_walking) at most twice: first of the asked speed; then, within the
/// training speeds, of the training mean. Every walk is probed: a model learned from a set of
/// mixed styles glided within its speeds (the second Bandai actor's, at 0.8x its mean: the left
/// toe never lifted, stance toe 82 cm/s), and the walk along the path cannot be asked without
/// its start depending on where the path ends. Throws std::invalid_argument as plan_speed.
SpeedChoice choose_speed(const LocomotionModel& model,
                         double speed_m_s,
                         const std::function<bool(double)>& probe_walks);

/// One line for the user (walk prints it as a note; "" when the cascade walked the asked speed
/// within the training's): the asked speed, the training range, and how the walk was made, e.g.
/// "2.5 m/s is beyond the training speeds 1.12-1.57 m/s: walked at 1.57 m/s and played 1.59x as
/// fast (the model's own walk at 2.5 m/s does not walk; docs/locomotion.md, \"Speeds beyond the
/// training\")".
std::string describe_speed(const LocomotionModel& model,
                           double speed_m_s,
                           const SpeedChoice& choice);

/// Does `motion` (at the model's frame time, on its skeleton) walk as walking does? Each foot's
/// contacts by the foot lock's rules (foot_track, contact_runs at walking_speed_m_s): as many for
/// one foot as for the other, within kMaxContactCountDifference (alternating feet: a limp swings
/// one foot twice per swing of the other); each foot in contact for kMinStanceFraction of the
/// frames (a sliding foot is never in contact); at most kMaxFlightFraction of the frames with
/// neither foot in contact (no flight: walking always has a foot down).
inline constexpr int kMaxContactCountDifference = 1;
inline constexpr double kMinStanceFraction = 0.3;  ///< walking's stance is ~60 % of a stride
/// A frame at some contacts' edges: the second Bandai actor's model at 1.3x its mean speed has 5
/// such frames in the probe's 240 (2.1 %, 16 contacts) and walks, its stance toes still; a glide
/// (the same model at 0.8x, a toe that never lifts) has 10 %, the active walks' model 26 %
/// beyond its fastest training walk 7 %.
inline constexpr double kMaxFlightFraction = 0.03;
bool is_walking(const LocomotionModel& model, const Motion& motion, double walking_speed_m_s);

/// The straight walk on which synthesis asks is_walking of a speed beyond the training's (s):
/// seven strides at a typical 1.1 s stride, enough for the contact counts to tell a limp (one
/// foot's extra swing per stride) from an alternation.
inline constexpr double kSpeedProbeS = 8.0;

/// `motion` (at the model's frame time) played at the plan's speed: its frames time_scale frames
/// apart, resampled to the model's frame time (resample: slerp of each joint's rotation). As it
/// is when time_scale is 1.
Motion play_at_speed(const LocomotionModel& model, const Motion& motion, const SpeedPlan& plan);

}  // namespace locoid
