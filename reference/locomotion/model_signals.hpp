/// @file
/// A capture's signals as a learned model sees them (the signals stage for evaluation, replay
/// and start poses): its layout checked against the model's skeleton, at the model's frame
/// time, extracted with the model's units and cutoff, every exp-map on the branch of the
/// model's operating points.
#pragma once

#include "reference/locomotion/capture.hpp"
#include "reference/locomotion/gait_signals.hpp"
#include "reference/locomotion/locomotion_model.hpp"

namespace locoid {

/// The branches of the model's operating points: each sub-model's output mean (cascade table).
ExpMapReference model_reference(const LocomotionModel& model);

/// The signals of `capture` for `model`; the resampled motion through `resampled` if not null.
/// Throws std::invalid_argument (the capture's name first) for another skeleton layout.
GaitSignals model_signals(const LocomotionModel& model,
                          const Capture& capture,
                          Motion* resampled = nullptr);

}  // namespace locoid
