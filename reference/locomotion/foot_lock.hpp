/// @file
/// Foot-contact cleanup after the cascade (DESIGN.md 2.7; Kovar, Schreiner and Gleicher 2002,
/// "Footskate cleanup for motion capture editing"): contacts detected from the synthesized feet,
/// each stance foot locked at one ground point, the legs re-solved by analytic two-link IK
/// (hip-knee-ankle) with blending in and out of contact, and no foot below the ground.
#pragma once

#include "reference/locomotion/locomotion_model.hpp"
#include "reference/locomotion/synthesis.hpp"

namespace locoid {

/// The constants (docs/locomotion.md gives their reasons).
struct FootLockOptions {
  /// A foot (its toe joint, the legs' last joint) is in contact while within this of the
  /// floor ...
  double contact_height_m = 0.05;
  /// ... and moving horizontally slower than this fraction of the walking speed (a planted foot
  /// moves at 0, a swinging one at about twice the walking speed; the raw model's stance feet
  /// slide at 0.3-0.5 of it on Bandai). 0.8 locked more frames but moved a replayed capture's
  /// joint-angle error by 0.62 degrees (0.6: 0.45).
  double contact_speed_fraction = 0.6;
  double min_contact_s = 0.15;  ///< shorter contacts are dropped (a swing foot passing low)
  double max_gap_s = 0.1;       ///< shorter gaps inside a contact are filled
  double blend_s = 0.12;        ///< the foot eases into / out of its lock over this time
};

/// The floor the model's toe joints stand on (Y, metres): the training trials composed at the
/// model's pelvis height (compose_motion), the median over trials of the 25th percentile of
/// their toe-joint heights (a walking foot is in stance about 60 % of the time, at one height).
double training_floor_m(const LocomotionModel& model);

/// The walk with the leg chains' exp-maps re-solved so that each contact of a foot keeps the toe
/// joint at one ground point: the mean position of the raw toe over the contact, not below the
/// floor (training_floor_m). Around a contact the target blends from the raw toe to the lock
/// and back (smoothstep over blend_s); every other frame keeps the raw toe but not below the
/// floor. Per frame and leg: the ankle target is the toe target minus the foot's raw world
/// offset (the foot keeps its world orientation); the knee bends about the hinge axis of
/// thigh and shank (the pelvis's left axis when nearly straight) until hip-ankle fits (a target
/// out of reach straightens the leg), the hip swings by the smallest rotation onto the target,
/// the ankle's local rotation restores the foot's orientation. Pelvis, spine and arms unchanged.
Walk foot_lock(const LocomotionModel& model, const Walk& walk, const FootLockOptions& options = {});

}  // namespace locoid
