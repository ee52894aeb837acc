/// @file
/// The rates the locomotion tests filter at: 30 fps, a typical step frequency (Bandai walks:
/// 1.7-2 Hz) and the model's preprocessing cutoff, a quarter of it.
#pragma once

#include "reference/locomotion/locomotion_model.hpp"

namespace locoid::test {

inline constexpr double kFrameTime = 1.0 / 30.0;
inline constexpr double kStepHz = 1.8;
inline constexpr double kCutoffHz = kCutoffPerStepFrequency * kStepHz;

}  // namespace locoid::test
