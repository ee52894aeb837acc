// The preprocessing filter (reference/locomotion/lowpass.hpp): the zero-phase Butterworth's
// measured frequency response against the analytic one, what passes unchanged, the step-frequency
// estimate, and the errors.
#include "reference/locomotion/lowpass.hpp"

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>
#include <string>
#include <vector>

#include "reference/locomotion/locomotion_model.hpp"
#include "tests/reference/locomotion/walk_rates.hpp"

namespace locoid {
namespace {

using test::kCutoffHz;
using test::kFrameTime;
using test::kStepHz;

// The analytic power gain of the forward-backward filter: the bilinear transform with the
// cutoff prewarped maps the analog Butterworth |H(j w)|^2 = 1 / (1 + (w / wc)^8) onto
// w = tan(pi f T) / tan(pi fc T); running it forwards and backwards squares |H| and cancels the
// phase, so the zero-phase gain is 1 / (1 + (tan(pi f T) / tan(pi fc T))^8), real and >= 0.
double analytic_gain(double f_hz, double fc_hz, double T) {
  const double w = std::tan(std::numbers::pi * f_hz * T) / std::tan(std::numbers::pi * fc_hz * T);
  return 1.0 / (1.0 + std::pow(w, 8));
}

// In-phase and quadrature amplitude of `y` at f over frames [first, last): least squares on
// [cos, sin]. A zero-phase filter of cos(2 pi f t) gives (gain, 0).
Eigen::Vector2d cos_sin_amplitudes(const Eigen::RowVectorXd& y,
                                   double f_hz,
                                   Eigen::Index first,
                                   Eigen::Index last) {
  Eigen::MatrixXd basis(last - first, 2);
  for (Eigen::Index t = first; t < last; ++t) {
    basis(t - first, 0) = std::cos(2 * std::numbers::pi * f_hz * kFrameTime * t);
    basis(t - first, 1) = std::sin(2 * std::numbers::pi * f_hz * kFrameTime * t);
  }
  return basis.colPivHouseholderQr().solve(y.segment(first, last - first).transpose());
}

struct Measured {
  double gain = 0, quadrature = 0;
};

// The filter's response to a unit cosine at f, measured on the middle half of a 60 s record
// (the end transients of the padded filter have decayed there).
Measured measured_response(double f_hz) {
  constexpr Eigen::Index kFrames = 1800;
  Eigen::MatrixXd x(1, kFrames);
  for (Eigen::Index t = 0; t < kFrames; ++t)
    x(0, t) = std::cos(2 * std::numbers::pi * f_hz * kFrameTime * t);
  const Eigen::MatrixXd y = zero_phase_lowpass(x, kCutoffHz, kFrameTime);
  const Eigen::Vector2d a = cos_sin_amplitudes(y.row(0), f_hz, kFrames / 4, 3 * kFrames / 4);
  return {a(0), a(1)};
}

TEST(Lowpass, AnalyticGainIsMinus6DbAtTheCutoff) {
  // The oracle itself: half the power of one Butterworth pass is -3 dB, squared -6 dB.
  EXPECT_NEAR(20 * std::log10(analytic_gain(kCutoffHz, kCutoffHz, kFrameTime)), -6.0206, 1e-4);
}

TEST(Lowpass, ResponseAtTheCutoffIsMinus6DbWithoutPhase) {
  const Measured m = measured_response(kCutoffHz);
  EXPECT_NEAR(m.gain, 0.5, 2e-3);
  EXPECT_NEAR(20 * std::log10(m.gain), -6.02, 0.05);
  EXPECT_NEAR(m.quadrature, 0, 2e-3) << "a zero-phase filter has no sine part";
}

TEST(Lowpass, ResponseFollowsTheAnalyticGainAcrossTheBand) {
  for (double ratio : {0.1, 0.5, 0.8, 1.0, 1.25, 1.5}) {
    const double f = ratio * kCutoffHz;
    const Measured m = measured_response(f);
    EXPECT_NEAR(m.gain, analytic_gain(f, kCutoffHz, kFrameTime), 2e-3) << "f / fc = " << ratio;
    EXPECT_NEAR(m.quadrature, 0, 2e-3) << "f / fc = " << ratio;
  }
}

TEST(Lowpass, ZigZagFrequenciesAreStronglyAttenuated) {
  // The lateral zig-zag is at the stride frequency (step / 2 = 2 fc), the vertical bob at the step
  // frequency (4 fc): the smooth path keeps 1 / (1 + 2^8) = 0.4 % and 1 / (1 + 4^8) = 0.0015 %
  // of them before prewarping; measured against the exact prewarped gain.
  const double stride_gain = analytic_gain(kStepHz / 2, kCutoffHz, kFrameTime);
  const double step_gain = analytic_gain(kStepHz, kCutoffHz, kFrameTime);
  EXPECT_LT(stride_gain, 1.0 / (1 + 256.0));  // prewarping steepens the digital filter
  EXPECT_LT(step_gain, 1.0 / (1 + 65536.0));
  const Measured stride = measured_response(kStepHz / 2), step = measured_response(kStepHz);
  EXPECT_NEAR(stride.gain, stride_gain, 2e-4);
  EXPECT_LT(20 * std::log10(std::abs(stride.gain)), -45.0);
  EXPECT_LT(std::abs(step.gain), 2e-4);
}

TEST(Lowpass, ConstantsPassUnchangedAtAnyLength) {
  // Each pass starts in the steady state of its first value (unity DC gain).
  for (Eigen::Index frames : {1, 2, 5, 97, 600}) {
    const Eigen::MatrixXd x = Eigen::MatrixXd::Constant(2, frames, -3.25);
    EXPECT_LT((zero_phase_lowpass(x, kCutoffHz, kFrameTime) - x).cwiseAbs().maxCoeff(), 1e-12)
        << frames << " frames";
  }
}

// The largest deviation of the filtered line 0.04 t (1.2 m/s at 30 fps) from itself.
double line_error(Eigen::Index frames) {
  Eigen::MatrixXd x(1, frames);
  for (Eigen::Index t = 0; t < frames; ++t) x(0, t) = 0.04 * static_cast<double>(t);
  return (zero_phase_lowpass(x, kCutoffHz, kFrameTime) - x).cwiseAbs().maxCoeff();
}

TEST(Lowpass, StraightLinesPassWithinTheStartTransient) {
  // The odd reflection continues a line as the same line, but each pass starts in the steady
  // state of a constant, not of a ramp: the ramp's transient (the forward pass lags by the
  // group delay, about 28 frames here) has decayed when it reaches the data only if the pad
  // (3 fs / fc = 200 frames, at most N - 1) is long enough. Measured (1.2 m/s at 30 fps, the same
  // in a NumPy transcription): 0.27 mm for N >= 200, 8 mm at N = 97, 6.7 cm at N = 50.
  EXPECT_LT(line_error(600), 5e-4);
  EXPECT_LT(line_error(200), 5e-4);
  EXPECT_LT(line_error(97), 1e-2);
  EXPECT_GT(line_error(50), 1e-2) << "short records are not exact (see lowpass.hpp)";
}

TEST(Lowpass, ChannelsAreFilteredIndependently) {
  constexpr Eigen::Index kFrames = 300;
  Eigen::MatrixXd x(2, kFrames);
  for (Eigen::Index t = 0; t < kFrames; ++t)
    x.col(t) << std::sin(0.3 * t), std::cos(0.05 * t) + 0.01 * t;
  const Eigen::MatrixXd both = zero_phase_lowpass(x, kCutoffHz, kFrameTime);
  for (Eigen::Index c = 0; c < 2; ++c)
    EXPECT_EQ(both.row(c), zero_phase_lowpass(x.row(c), kCutoffHz, kFrameTime).row(0));
}

TEST(Lowpass, ShortAndEmptyRecords) {
  EXPECT_EQ(zero_phase_lowpass(Eigen::MatrixXd(2, 0), kCutoffHz, kFrameTime).cols(), 0);
  const Eigen::MatrixXd one = Eigen::MatrixXd::Constant(3, 1, 4.0);
  const Eigen::MatrixXd y = zero_phase_lowpass(one, kCutoffHz, kFrameTime);
  ASSERT_EQ(y.rows(), 3);
  ASSERT_EQ(y.cols(), 1);
  EXPECT_LT((y - one).norm(), 1e-12);
}

TEST(Lowpass, RejectsBadSettingsAndValues) {
  const Eigen::MatrixXd x = Eigen::MatrixXd::Ones(1, 10);
  EXPECT_THROW(zero_phase_lowpass(x, kCutoffHz, 0.0), std::invalid_argument);
  EXPECT_THROW(zero_phase_lowpass(x, kCutoffHz, -kFrameTime), std::invalid_argument);
  EXPECT_THROW(zero_phase_lowpass(x, 0.0, kFrameTime), std::invalid_argument);
  EXPECT_THROW(zero_phase_lowpass(x, 15.0, kFrameTime), std::invalid_argument);  // = Nyquist
  EXPECT_THROW(zero_phase_lowpass(x, std::nan(""), kFrameTime), std::invalid_argument);
  Eigen::MatrixXd bad = x;
  bad(0, 3) = std::numeric_limits<double>::infinity();
  EXPECT_THROW(zero_phase_lowpass(bad, kCutoffHz, kFrameTime), std::invalid_argument);
  try {
    zero_phase_lowpass(x, 20.0, kFrameTime);
    ADD_FAILURE() << "no exception";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("hint"), std::string::npos) << e.what();
  }
}

// A pelvis height: the bob at the step frequency, a weaker sway harmonic and a slow drift.
Eigen::VectorXd pelvis_height(Eigen::Index frames, double step_hz, double phase) {
  Eigen::VectorXd h(frames);
  for (Eigen::Index t = 0; t < frames; ++t) {
    const double s = kFrameTime * static_cast<double>(t);
    h(t) = 0.9 + 0.02 * std::cos(2 * std::numbers::pi * step_hz * s + phase) +
           0.005 * std::cos(2 * std::numbers::pi * 0.5 * step_hz * s) + 0.001 * s;
  }
  return h;
}

TEST(DominantFrequency, FindsTheStepFrequencyOfSeveralSignals) {
  const std::vector<Eigen::VectorXd> one = {pelvis_height(300, 1.83, 0.4)};
  EXPECT_NEAR(dominant_frequency_hz(one, kFrameTime, 1.0, 3.5), 1.83, 0.01 + 1e-9);
  // Two captures at 1.8 and 1.9 Hz of different lengths: the summed periodogram peaks between.
  const std::vector<Eigen::VectorXd> two = {pelvis_height(400, 1.8, 0.0),
                                            pelvis_height(420, 1.9, 1.0)};
  const double f = dominant_frequency_hz(two, kFrameTime, 1.0, 3.5);
  EXPECT_GE(f, 1.8 - 0.01);
  EXPECT_LE(f, 1.9 + 0.01);
  // The band excludes the bob: the sway harmonic at half the step frequency wins.
  EXPECT_NEAR(dominant_frequency_hz(one, kFrameTime, 0.5, 1.2), 0.915, 0.02);
}

TEST(DominantFrequency, RejectsBadInput) {
  const std::vector<Eigen::VectorXd> ok = {pelvis_height(100, 1.8, 0)};
  EXPECT_THROW(dominant_frequency_hz({}, kFrameTime, 1.0, 3.5), std::invalid_argument);
  EXPECT_THROW(dominant_frequency_hz(ok, kFrameTime, 3.5, 1.0), std::invalid_argument);
  EXPECT_THROW(dominant_frequency_hz(ok, kFrameTime, 0.0, 3.5), std::invalid_argument);
  EXPECT_THROW(dominant_frequency_hz(ok, kFrameTime, 1.0, 15.0), std::invalid_argument);
  const std::vector<Eigen::VectorXd> short_signal = {Eigen::VectorXd::Ones(3)};
  EXPECT_THROW(dominant_frequency_hz(short_signal, kFrameTime, 1.0, 3.5), std::invalid_argument);
}

}  // namespace
}  // namespace locoid
