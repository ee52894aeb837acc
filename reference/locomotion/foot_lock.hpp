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
  /// A toe joint on the floor (within floor_contact_height_m) stays in contact after the
  /// contact proper ends, up to a faster speed (floor_contact_speed_fraction of the walking
  /// speed) and for at most max_floor_extension_s: the slow model's stance toe slides forward on
  /// the floor at 0.8-1.1 x the walking speed before it lifts (Bandai model at 0.8 m/s), which
  /// contact_speed_fraction does not catch; a swinging toe moves at 2-3 x the walking speed.
  /// Longer or faster extensions moved a replayed capture's joint-angle error by more than the
  /// 0.5 degrees the cleanup may cost (0.1 s: 0.51-0.53; 0.2 s: 0.62) and made the IK twist the
  /// hip out of the training range on the 180 deg arc of radius 1 m. With the toe pivot below,
  /// 0.13 s costs 0.35 degrees on the replayed captures and plants the Bandai model's 0.8 m/s
  /// stance toe (0 cm/s, 0.07 s: 14.6); 0.17 s: 0.38 degrees.
  double floor_contact_height_m = 0.01;
  double floor_contact_speed_fraction = 1.0;
  double max_floor_extension_s = 0.13;
  /// Walking has no flight phase: at a frame where neither foot is in contact by the rules above
  /// while one swings faster than this fraction of the walking speed, the other (the slower,
  /// within contact_height_m of the floor) is in contact. In a tight turn the raw model's outer
  /// stance toe slides forward on the floor at about the walking speed (S1, S2 walk the legs as
  /// on a line while the heading turns), too fast for contact_speed_fraction, while the other
  /// foot swings at 2-3 x the walking speed. Measured (`walk --pelvis-from`, learned on the other
  /// 9 Bandai walks; stance toe medians right / left): held-out turn-right 24 / 86 -> 0 / 16
  /// cm/s, turn-left 11 / 11 -> 0 / 0; the bare 180 deg arc of radius 1 m at 1.1 m/s 30 -> 3
  /// (0.8 m/s: 51 -> 45, 1.6 m/s: 54 / 100 -> 38 / 32); the straight walks unchanged; the
  /// replayed captures' joint-angle change 0.33 -> 0.41 degrees (locomotion/bandai, bound 0.5).
  double support_swing_speed_fraction = 1.5;
  double min_contact_s = 0.15;  ///< shorter contacts are dropped (a swing foot passing low)
  double max_gap_s = 0.1;       ///< shorter gaps inside a contact are filled
  double blend_s = 0.12;        ///< the foot eases into / out of its lock over this time
  /// Between two contacts the toe joint is lifted (a sin^2 bump over the swing, added to the
  /// raw height) until its highest point is at least this far above the floor: a swing toe that
  /// stays within contact_height drags along the floor at swing speed (Bandai model at 0.8 m/s:
  /// 3-5 cm, and a median toe speed of 67 cm/s near the floor). The Bandai captures' swing toe
  /// joint peaks at 12-15 cm; 0.10 m is below that, so a walk that lifts its feet is left
  /// alone. Measured (`locoid suite --cases 'synthesis/*:locomotion/*'`): 0.08 m left the Bandai
  /// 0.8 m/s line's stance toe at 13.9 cm/s and the procedural 60 s line's at 17.5 (swing frames
  /// below 5 cm count as stance); 0.09 m still failed the Bandai walks; 0.10 m: 0 and 8.8 cm/s,
  /// the replayed Bandai capture's joint-angle error +0.48 degrees; 0.12 m: +0.63, over the 0.5
  /// the cleanup may cost.
  double swing_clearance_m = 0.10;
  /// How a moved toe is reached: 0 carries the ankle with the toe (the foot keeps its world
  /// orientation, hip and knee take the whole correction), 1 keeps the ankle as near the raw one
  /// as the foot's length allows (the foot rotates about the toe, as it does when the heel rises
  /// at toe-off). Joint-angle error the cleanup adds to replayed Bandai captures
  /// (locomotion/bandai): 0.49 degrees at 0, 0.38 at 0.15, 0.34 at 0.25-0.35, 0.38 at 0.45, 0.93
  /// at 1 (the whole correction in the ankle); the synthesized walks' stance toes are the same.
  double toe_pivot = 0.3;
};

/// The floor the model's toe joints stand on (Y, metres): the training trials composed at the
/// model's pelvis height (compose_motion), the median over trials of the 5th percentile of
/// their toe-joint heights: the height of their lowest stance toes (a walking foot is in stance
/// about 60 % of the time, at one height within a centimetre).
double training_floor_m(const LocomotionModel& model);

/// The walk with the leg chains' exp-maps re-solved so that each contact of a foot keeps the toe
/// joint at one ground point: the mean position of the raw toe over the contact, not below the
/// floor (training_floor_m). Around a contact the target blends from the raw toe to the lock
/// and back (smoothstep over blend_s); every other frame keeps the raw toe but not below the
/// floor. Per frame and leg: the ankle target is at the foot's length from the toe target,
/// between the raw ankle carried with the toe and the raw ankle itself (toe_pivot), and the foot
/// turns about the toe by the least rotation onto it; the knee bends about the hinge axis of
/// thigh and shank (the pelvis's left axis when nearly straight) until hip-ankle fits (a target
/// out of reach straightens the leg), the hip swings by the smallest rotation onto the target,
/// the ankle's local rotation gives the foot its turned orientation. Pelvis, spine and arms
/// unchanged.
Walk foot_lock(const LocomotionModel& model, const Walk& walk, const FootLockOptions& options = {});
/// The same on a floor the caller already has (training_floor_m(model): it composes every
/// training trial, so a caller that needs it too computes it once).
Walk foot_lock(const LocomotionModel& model,
               const Walk& walk,
               double floor_m,
               const FootLockOptions& options = {});

}  // namespace locoid
