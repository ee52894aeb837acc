/// @file
/// Foot-contact cleanup after the cascade (DESIGN.md 2.7; Kovar, Schreiner and Gleicher 2002,
/// "Footskate cleanup for motion capture editing"): contacts detected from the synthesized feet,
/// each stance foot locked at one ground point, the legs re-solved by analytic two-link IK
/// (hip-knee-ankle) with blending in and out of contact, and no foot below the ground.
#pragma once

#include "reference/locomotion/cascade.hpp"
#include "reference/locomotion/locomotion_model.hpp"
#include "reference/locomotion/walk_check.hpp"

namespace locoid {

/// The walk with the leg chains' exp-maps re-solved so that each contact of a foot (contacts.hpp,
/// with model.tuning.foot_lock) keeps the toe joint at one ground point: the mean position of
/// the raw toe over the contact's core, not below the floor (model.floor_m). Around a contact the
/// target blends from the raw toe to the lock and back (smoothstep over blend_s); every other frame
/// keeps the raw toe but not below the floor. Per frame and leg: the ankle target is at the foot's
/// length from the toe target, between the raw ankle carried with the toe and the raw ankle itself
/// (toe_pivot), and the foot turns about the toe by the least rotation onto it; the knee bends
/// about the hinge axis of thigh and shank (the pelvis's left axis when nearly straight) until
/// hip-ankle fits (a target out of reach straightens the leg), the hip swings by the smallest
/// rotation onto the target, the ankle's local rotation gives the foot its turned orientation.
/// Pelvis, spine and arms unchanged.
/// The contact speeds are fractions of walking_speed_m_s (at least 0.1 m/s): along a path the
/// commanded speed, so that the cleanup of a frame never depends on how long the walk is.
Walk foot_lock(const LocomotionModel& model,
               const TrainingRanges& ranges,
               const Walk& walk,
               double walking_speed_m_s);
/// The same with the training ranges and the walk's own mean horizontal speed (a replayed
/// capture, cleaned up as a whole).
Walk foot_lock(const LocomotionModel& model, const Walk& walk);

}  // namespace locoid
