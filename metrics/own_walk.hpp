/// @file
/// Does a learned model walk like its own captures? learn's check of what it made
/// (docs/locomotion.md, "The model's own walk"): the model walks a straight line at its captures'
/// mean speed, and the walk's cadence, knee range per stride and swing toe clearance are held to
/// the training trials' own, with the bounds the suite's generality cases hold every set to at
/// its speed. Why at learn: a set the model cannot follow is the user's, and the figures say so
/// before any walk is asked (one 8.2 s capture of the second Bandai actor's tired walk learned a
/// model whose knees swung 0.64x the capture's; with both of that gait's captures, 0.99x).
#pragma once

#include <array>
#include <string>
#include <vector>

#include "metrics/gait_metrics.hpp"
#include "reference/locomotion/locomotion_model.hpp"

namespace locoid::metrics {

/// One figure of a walk against the same figure of the captures it is compared with: the ratio
/// walk / captured must lie in [min, max] (issue 25's bounds: cadence within 10 %, knee range
/// per stride within 20 %, swing toe clearance within 40 %).
struct GaitBound {
  const char* score;  ///< the suite's name: "<walk>.<score>_vs_captured"
  const char* what;   ///< in words, for a message
  const char* unit;
  double min, max;
};
inline constexpr std::array<GaitBound, 3> kGaitBounds = {{
    {"cadence", "cadence", "steps/min", 0.9, 1.1},
    {"knee_range", "knee range per stride", "deg", 0.8, 1.2},
    {"swing_clearance", "swing toe clearance", "cm", 0.6, 1.4},
}};

/// The median of the finite values of `v` (a capture without strides has a NaN cadence); NaN when
/// none is finite.
double median_of_finite(std::vector<double> v);

/// The figures of kGaitBounds, in its order (NaN where the gait has none: no strides, no swing).
std::array<double, kGaitBounds.size()> gait_figures(const GaitMetrics& g);

/// How long the model's own walk lasts, s: about ten strides at any cadence, so that the medians
/// per stride hold out a start and an end.
inline constexpr double kOwnWalkSeconds = 10;

/// The model's straight walk of kOwnWalkSeconds at its mean training speed (synthesize_along_path,
/// as `locoid walk` makes it) against its training trials (trial_motion), each measured on the
/// model's training floor: "" when each figure of the walk is within its bound of the trials'
/// median, else one sentence naming the walk and every figure out of its bound, or the walk's
/// refusal.
std::string own_walk_disagreement(const LocomotionModel& model);

}  // namespace locoid::metrics
