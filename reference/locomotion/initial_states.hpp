/// @file
/// Where the cascade starts: the initial state of each sub-model.
#pragma once

#include <cstddef>

#include "reference/locomotion/cascade.hpp"
#include "reference/locomotion/gait_signals.hpp"
#include "reference/locomotion/locomotion_model.hpp"

namespace locoid {

/// The default when no start pose is given: every state zero, i.e. each sub-model starts at its
/// operating point (the training mean pose), then warmed up on a past (warmup_past.hpp). A
/// training trial's identified x0 is not a better start: it was fitted with that trial's inputs,
/// and with another input it starts a transient (Bandai, learned on 7 normal walks, 008 held
/// out: 14.4 degrees mean error instead of 7.4).
InitialStates zero_initial_states(const LocomotionModel& model);

/// The index of the training trial whose speed is nearest `speed_m_s` (the first of equals).
std::size_t nearest_trial(const LocomotionModel& model, double speed_m_s);

/// The identified initial states (all seven, so their gait phases agree) of trial `trial`.
InitialStates trial_initial_states(const LocomotionModel& model, std::size_t trial);

/// The paper's eq. (16) for every sub-model, from the first s frames (s: that sub-model's block
/// rows) of a reference clip on the learned skeleton (its signals by extract_gait_signals).
/// Throws std::invalid_argument if the clip is shorter than the largest s.
InitialStates start_pose_initial_states(const LocomotionModel& model, const GaitSignals& clip);

}  // namespace locoid
