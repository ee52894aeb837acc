/// @file
/// The preprocessing filter of the locomotion model (Suleiman et al., section IV): a zero-phase
/// low-pass filter that splits the pelvis path X into its slow part X_bar and the zig-zags
/// X_tilde = X - X_bar, and the step-frequency estimate its cutoff is set from.
#pragma once

#include <Eigen/Core>
#include <span>

namespace locoid {

/// 4th-order Butterworth low-pass (two biquads from the bilinear transform with a prewarped
/// cutoff) run forward and then backward, so the result has no phase lag (magnitude response
/// 1 / (1 + (f / fc)^8), -6 dB at fc). The ends are padded by odd reflection about the first and
/// last sample (min(N - 1, 3 fs / fc) samples) and each pass starts from the filter's steady
/// state for its first padded value, so a constant passes unchanged. A straight line passes
/// only up to the ramp's start transient (the steady state is a constant's): 0.27 mm for a line
/// at 1.2 m/s, 30 fps, fc = 0.45 Hz and N >= 3 fs / fc; 8 mm at N = 97, 6.7 cm at N = 50
/// (tests/reference/locomotion/lowpass_test.cpp).
/// signals: channels x N. Throws std::invalid_argument unless the frame time is > 0, the cutoff
/// is in (0, Nyquist) and every value is finite.
Eigen::MatrixXd zero_phase_lowpass(const Eigen::Ref<const Eigen::MatrixXd>& signals,
                                   double cutoff_hz,
                                   double frame_time_s);

/// The frequency in [min_hz, max_hz] (grid of 0.01 Hz) with the largest summed periodogram
/// power of the mean-removed signals (all sampled every frame_time_s), e.g. the step frequency
/// from the vertical bob of the pelvis of several captures. Throws std::invalid_argument for an
/// empty list, a signal shorter than 4 samples, or a band outside (0, Nyquist).
double dominant_frequency_hz(std::span<const Eigen::VectorXd> signals,
                             double frame_time_s,
                             double min_hz,
                             double max_hz);

}  // namespace locoid
