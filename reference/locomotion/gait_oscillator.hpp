/// @file
/// The zig-zag oscillator as synthesis plays it (DESIGN.md 2.7): the identified output-only
/// model (the paper's eq. 20) with its oscillatory modes moved onto the unit circle, their
/// eigenvectors (the shape of the zig-zag) kept, and their frequencies set from the step
/// frequency of the commanded speed; and that step frequency as a function of speed.
#pragma once

#include "reference/ident/state_space.hpp"

namespace locoid {

/// Walking's step length grows with speed as s ~ v^0.42 (Grieve 1968; the preferred
/// speed-step length relation that Kuo 2001, J. Biomech. Eng. 123:264-269, predicts), so the
/// step frequency f = v / s grows as v^0.58. docs/locomotion.md has the reason for the choice.
inline constexpr double kStepFrequencySpeedExponent = 0.58;

/// The step frequency at speed_m_s of a walker who steps at reference_hz at reference_m_s:
/// reference_hz (speed / reference)^exponent (OscillatorTuning::step_frequency_speed_exponent).
/// Throws std::invalid_argument unless all three are positive and finite.
double step_frequency_at(double speed_m_s,
                         double reference_m_s,
                         double reference_hz,
                         double exponent = kStepFrequencySpeedExponent);

/// How much larger the pelvis bob of a gait is than that of a reference gait of the same walker:
/// in the inverted-pendulum model of walking (Kuo 2007, "The six determinants of gait and the
/// inverted pendulum analogy", Hum. Mov. Sci. 26:617-656) the pelvis rises over a step of length
/// s by L (1 - cos theta) ~ s^2 / (8 L) for a leg of length L, so the bob grows as (s / s_ref)^2.
/// The Bandai walks' bobs grow faster than that with speed: 2.9-3.1 cm peak to peak at 1.08-1.13
/// m/s, 3.8-4.1 at 1.19-1.29 (docs/locomotion.md), 1.32x where step lengths scaled as
/// step_frequency_at predicts (s ~ v^0.42) give 1.10x, so the scaling errs on the small side.
/// Throws std::invalid_argument unless both lengths are positive and finite.
double bob_amplitude_ratio(double step_m, double reference_step_m);

/// The output-only model with its gait modes sustained and retimed; A = V diag(lambda) V^-1
/// with the eigenvectors V kept (C unchanged):
///  - a complex mode at w rad/frame is harmonic h = round(w / stride_rad) of the stride (one
///    gait cycle: half the step frequency); if h >= 1 its eigenvalue becomes
///    e^{i h r stride_rad}: on the unit circle (it neither decays nor grows), at an exact
///    multiple of the new stride frequency (so the harmonics keep their phase relation for any
///    duration; the identified ones are off by a few percent, e.g. 1.81 and 3.61 Hz against 2
///    and 4 x 0.88, and drift apart within a minute);
///  - modes with h = 0 (slower than half a stride) and real modes keep their eigenvalue, but
///    never beyond the unit circle (real ones clamped to [-1, 1], complex ones to modulus 1):
///    they are not the gait, and an identified |lambda| > 1 would grow without bound.
/// Throws std::invalid_argument unless r > 0 and stride_rad > 0, every new frequency is below
/// Nyquist, and A is diagonalizable.
StateSpaceModel sustained_oscillator(const StateSpaceModel& model,
                                     double stride_rad,
                                     double frequency_ratio);

}  // namespace locoid
