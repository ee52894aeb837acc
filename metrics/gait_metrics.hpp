/// @file
/// Gait metrics of one motion (DESIGN.md 2.7): does it walk? Per foot the stance speed and the
/// fraction of frames the foot is still, cadence and step length from the feet, step length x
/// cadence against the walking speed, the knee flexion range per stride and its trend over the
/// walk, ground penetration, the largest knee angle and toe height at the start and the end,
/// and the pelvis heading and trunk lean into turns. Definitions, constants and the figures of
/// real captures: docs/locomotion_data.md ("Gait metrics").
#pragma once

#include <limits>
#include <string>
#include <utility>
#include <vector>

#include "reference/skeleton/chains.hpp"
#include "reference/skeleton/skeleton.hpp"

namespace locoid::metrics {

/// The constants of the definitions (docs/locomotion_data.md gives each one's reason).
struct GaitParams {
  double still_speed_m_s = 0.10;   ///< a foot slower than this (horizontally) is still
  double contact_height_m = 0.05;  ///< stance: the toe joint within this of its floor
  /// The floor the toe joints stand on (Y, metres); NaN: each foot's own stance height in the
  /// clip (the median height of its still frames, else its 10th height percentile).
  double floor_m = std::numeric_limits<double>::quiet_NaN();
  double step_hysteresis_m = 0.05;  ///< a new step needs the feet this far apart fore-aft
  double path_cutoff_hz = 0.5;      ///< low-pass of the pelvis path (direction of travel)
  double edge_window_s = 1.0;       ///< "the first and last second"
  double trend_window_s = 10.0;     ///< knee range of the first vs the last window
  double turn_rate_deg_s = 10.0;    ///< frames turning faster than this are in a turn
  double default_stride_s = 1.1;    ///< the knee-range window when no steps are found
};

struct FootGait {
  double floor_m = 0;                   ///< the stance height used (GaitParams::floor_m)
  double stance_fraction = 0;           ///< frames with the toe within contact_height of it
  double stance_speed_median_cm_s = 0;  ///< median horizontal toe speed over those (NaN: none)
  double still_fraction = 0;            ///< frames with the toe slower than still_speed
  double penetration_cm = 0;            ///< how far the toe goes below the floor (>= 0)
  /// Swing toe clearance: the median over the foot's swings (runs of frames that are not still,
  /// with still frames before and after) of the toe's highest point above the floor (NaN: no
  /// swing).
  double swing_clearance_cm = 0;
  int swings = 0;  ///< the swings counted
};

/// The largest knee flexion (either knee) and toe height above the floor (either foot) in one
/// window of the walk.
struct EdgePose {
  double knee_max_deg = 0;
  double toe_height_max_cm = 0;
};

/// The per-frame series the metrics are computed from, one value per frame (the report's foot and
/// knee plots, docs/results_schema.md "plots.synthesis").
struct FootSeries {
  std::vector<double> toe_height_m;  ///< toe joint above FootGait::floor_m
  std::vector<double> speed_m_s;     ///< toe joint's horizontal speed
  std::vector<bool> stance;          ///< toe_height_m < GaitParams::contact_height_m
  std::vector<double> knee_deg;      ///< that leg's knee flexion (0: straight)
};

struct GaitMetrics {
  FootGait right, left;
  FootSeries right_series, left_series;
  double duration_s = 0;
  double speed_m_s = 0;          ///< mean horizontal speed of the low-passed pelvis path
  int steps = 0;                 ///< fore-aft extrema of the feet's separation
  double cadence_steps_min = 0;  ///< NaN with fewer than 2 steps
  double step_length_m = 0;      ///< median fore-aft separation at the steps (NaN: no step)
  double step_speed_m_s = 0;     ///< step length x cadence / 60
  double step_speed_ratio = 0;   ///< step_speed_m_s / speed_m_s
  /// Frames where neither foot is in stance (a flight phase, or both feet in the air).
  int no_support_frames = 0;
  /// Knee flexion range (max - min, mean of both knees) in consecutive stride windows.
  std::vector<double> knee_range_per_stride_deg;
  double stride_s = 0;              ///< the window: 2 steps at the cadence (default_stride_s)
  double knee_range_deg = 0;        ///< median over the strides
  double knee_range_first_deg = 0;  ///< median over the strides of the first trend window
  double knee_range_last_deg = 0;   ///< ... and of the last one
  double knee_trend = 0;            ///< last / first
  EdgePose start, end;              ///< the first and last edge_window_s
  int turning_frames = 0;           ///< frames turning faster than turn_rate_deg_s
  /// Mean over the turning frames, signed positive towards the inside of the turn (NaN: none):
  double pelvis_into_turn_deg = 0;  ///< pelvis facing minus direction of travel
  double trunk_lean_deg = 0;        ///< pelvis-to-head line from the vertical, sideways
};

/// The metrics of `motion` (BVH convention, +Y up; world positions by forward kinematics, in
/// metres with meters_per_unit). The feet are the legs' last joints (foot_joint), the knees the
/// legs' second joints, the head the spine's last joint. Throws std::invalid_argument for a
/// motion that does not fit the skeleton, with NaN/Inf or fewer than 3 frames, or legs of fewer
/// than 3 joints.
GaitMetrics gait_metrics(const Skeleton& skeleton,
                         const ChainAssignment& chains,
                         const Motion& motion,
                         double meters_per_unit,
                         const GaitParams& params = {});

/// The walk's figures by name, the worse foot for the per-foot ones (the larger stance speed
/// and penetration, the smaller still fraction): what the suite's synthesis cases score per
/// walk and `locoid eval` reports per motion. NaN where a figure is undefined (no stance frame,
/// fewer than 2 steps, no turn).
std::vector<std::pair<std::string, double>> gait_summary(const GaitMetrics& g);
/// The worse foot's stance-toe median speed (cm/s) and still fraction, as gait_summary names
/// them stance_speed_median_cm_s and still_fraction.
double worse_stance_speed_cm_s(const GaitMetrics& g);
double worse_still_fraction(const GaitMetrics& g);

}  // namespace locoid::metrics
