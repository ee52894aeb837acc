/// @file
/// The zig-zags of an artificial path (Suleiman et al., section IV): the output-only model of
/// the preprocessing split (eq. 20) played as a sustained oscillator at the commanded speed's
/// cadence, added back to the smooth path, X = X_bar + R_y(theta) X_tilde.
#pragma once

#include <Eigen/Core>
#include <cstddef>

#include "reference/locomotion/locomotion_model.hpp"
#include "reference/locomotion/trajectory.hpp"
#include "reference/locomotion/tuning.hpp"

namespace locoid {

/// How the zig-zag oscillator is played.
enum class ZigzagOscillator {
  /// sustained_oscillator (gait_oscillator.hpp) at r = step_frequency_at(v) / step frequency, v
  /// the path's mean speed: the gait keeps its amplitude for any duration and its cadence
  /// follows speed (Bandai, 60 s line: knee range 40 -> 1 deg with the free response). Its
  /// state is fitted to the zig-zag of the training trial nearest in speed (fit_trial_zigzag).
  kSustained,
  /// The paper's free response C A^t z0 + y_mean from a given state z0 (free_zigzag): it decays
  /// (rho(A) = 0.998 on Bandai, 1/e in 17 s) at the training cadence whatever the speed.
  kFreeResponse,
};

/// The sustained oscillator's fit to one training trial's zig-zag.
struct TrialZigzag {
  std::size_t trial = 0;
  double frequency_ratio = 1;  ///< the trial's step frequency / the model's
  Eigen::VectorXd z0;          ///< the oscillator's state at the trial's first frame
};

/// The state: least squares of the sustained model, at that trial's own step frequency, on the
/// zig-zag of the trial. The trial's frequency ratio is the one whose fit leaves the least
/// residual (a coarse then a fine grid over OscillatorTuning's band), not the relation's for
/// its speed: the model's step frequency is the peak of all trials' periodograms, not the
/// cadence at their mean speed, and a trial's own cadence is off the relation by its step
/// length; fitted at a frequency a few per cent off, the oscillation drifts out of phase over
/// the trial and the least squares shrinks it. Measured on 8 procedural trials (seed 5), 12 m at
/// 1.3 m/s from each trial in turn: at the relation's ratio the fits left 48-98 % of the zig-zag
/// unexplained and five of the eight walks stepped short (step x cadence 0.55-0.78 of the
/// speed, stance toes at 26-148 cm/s); at the fitted ratio 6-17 % and 0.96-1.11, stance toes at
/// <= 6 cm/s. The trial's identified x0 is not the start: it was fitted to the decaying free
/// response, which starts the fast-decaying harmonics large so that their average over the
/// trial is right; on the unit circle they would stay that large (Bandai: knee range 74-82
/// degrees, captures 68).
TrialZigzag fit_trial_zigzag(const LocomotionModel& model,
                             std::size_t trial,
                             const OscillatorTuning& tuning);

/// The sustained zig-zag X_tilde (heading frame, metres, operating point included) over
/// `frames` frames of a walk at speed_m_s > 0 (a model with training trials): from the nearest
/// trial's fit, at step_frequency_at(speed), the bob scaled by bob_amplitude_ratio from the
/// trial's step to the commanded one. The sway is not scaled: as a linear inverted
/// pendulum's, (1 - sech(omega / 2 f)) (Hof et al. 2005; 1.25 at 0.8 m/s, 0.76 at 1.6 on
/// Bandai), PS took the sway for another step and the stance toes slid (Bandai 0.8 / 1.6 m/s
/// lines: 61 / 83 cm/s against 0, step x cadence 0.69 of the speed at 1.6).
Eigen::Matrix3Xd synthesize_zigzag(const LocomotionModel& model,
                                   double speed_m_s,
                                   Eigen::Index frames,
                                   const OscillatorTuning& tuning);

/// The output-only model of eq. (20): X_tilde_t = C A^t z0 + y_mean, t < frames.
Eigen::Matrix3Xd free_zigzag(const LocomotionModel& model,
                             const Eigen::VectorXd& z0,
                             Eigen::Index frames);

/// X = X_bar + R_y(theta) X_tilde, frame by frame (X_tilde: 3 x frames of `smooth`).
PelvisTrajectory add_zigzag(const PelvisTrajectory& smooth, const Eigen::Matrix3Xd& zigzag);

}  // namespace locoid
