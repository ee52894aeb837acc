#include "reference/locomotion/lowpass.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <complex>
#include <numbers>
#include <stdexcept>
#include <string>
#include <vector>

namespace locoid {
namespace {

// One low-pass biquad, direct form II transposed (RBJ cookbook coefficients).
struct Biquad {
  double b0, b1, b2, a1, a2;
};

// The two sections of a 4th-order Butterworth: Q = 1 / (2 cos(pi/8)), 1 / (2 cos(3 pi/8)).
std::array<Biquad, 2> butterworth4(double cutoff_hz, double frame_time_s) {
  const double K = std::tan(std::numbers::pi * cutoff_hz * frame_time_s);  // prewarped
  std::array<Biquad, 2> sections{};
  const std::array<double, 2> Q = {1.0 / (2.0 * std::cos(std::numbers::pi / 8)),
                                   1.0 / (2.0 * std::cos(3.0 * std::numbers::pi / 8))};
  for (std::size_t i = 0; i < 2; ++i) {
    const double norm = 1.0 / (1.0 + K / Q[i] + K * K);
    const double b0 = K * K * norm;
    sections[i] = {b0, 2 * b0, b0, 2 * (K * K - 1) * norm, (1 - K / Q[i] + K * K) * norm};
  }
  return sections;
}

// Filters x in place through one section, starting in the steady state of x[0] (unity DC gain:
// z2 = (b2 - a2) x0, z1 = (b1 - a1) x0 + z2).
void run(const Biquad& f, std::vector<double>& x) {
  double z2 = (f.b2 - f.a2) * x.front();
  double z1 = (f.b1 - f.a1) * x.front() + z2;
  for (double& v : x) {
    const double in = v;
    const double out = f.b0 * in + z1;
    z1 = f.b1 * in - f.a1 * out + z2;
    z2 = f.b2 * in - f.a2 * out;
    v = out;
  }
}

}  // namespace

Eigen::MatrixXd zero_phase_lowpass(const Eigen::Ref<const Eigen::MatrixXd>& signals,
                                   double cutoff_hz,
                                   double frame_time_s) {
  if (!(std::isfinite(frame_time_s) && frame_time_s > 0))
    throw std::invalid_argument("zero_phase_lowpass: expected a frame time > 0, got " +
                                std::to_string(frame_time_s));
  const double nyquist = 0.5 / frame_time_s;
  if (!(std::isfinite(cutoff_hz) && cutoff_hz > 0 && cutoff_hz < nyquist))
    throw std::invalid_argument("zero_phase_lowpass: expected a cutoff in (0, " +
                                std::to_string(nyquist) + ") Hz, got " + std::to_string(cutoff_hz) +
                                " (hint: the cutoff must be below half the frame rate)");
  if (!signals.allFinite())
    throw std::invalid_argument("zero_phase_lowpass: the signals hold NaN or Inf");
  const Eigen::Index N = signals.cols();
  Eigen::MatrixXd out(signals.rows(), N);
  if (N == 0) return out;
  const auto sections = butterworth4(cutoff_hz, frame_time_s);
  const Eigen::Index pad = std::min<Eigen::Index>(
      N - 1, static_cast<Eigen::Index>(std::ceil(3.0 / (cutoff_hz * frame_time_s))));
  std::vector<double> x(static_cast<std::size_t>(N + 2 * pad));
  for (Eigen::Index c = 0; c < signals.rows(); ++c) {
    const auto s = signals.row(c);
    // Odd reflection: 2 s[0] - s[k] before the start, 2 s[N-1] - s[N-1-k] after the end.
    for (Eigen::Index k = 0; k < pad; ++k) {
      x[static_cast<std::size_t>(k)] = 2 * s(0) - s(pad - k);
      x[static_cast<std::size_t>(pad + N + k)] = 2 * s(N - 1) - s(N - 2 - k);
    }
    for (Eigen::Index t = 0; t < N; ++t) x[static_cast<std::size_t>(pad + t)] = s(t);
    for (const Biquad& f : sections) run(f, x);
    std::reverse(x.begin(), x.end());
    for (const Biquad& f : sections) run(f, x);
    std::reverse(x.begin(), x.end());
    for (Eigen::Index t = 0; t < N; ++t) out(c, t) = x[static_cast<std::size_t>(pad + t)];
  }
  return out;
}

double dominant_frequency_hz(std::span<const Eigen::VectorXd> signals,
                             double frame_time_s,
                             double min_hz,
                             double max_hz) {
  if (signals.empty()) throw std::invalid_argument("dominant_frequency_hz: no signals");
  if (!(frame_time_s > 0 && min_hz > 0 && max_hz > min_hz && max_hz < 0.5 / frame_time_s))
    throw std::invalid_argument("dominant_frequency_hz: expected 0 < min_hz < max_hz < " +
                                std::to_string(0.5 / frame_time_s) + " Hz, got [" +
                                std::to_string(min_hz) + ", " + std::to_string(max_hz) + "]");
  for (const Eigen::VectorXd& s : signals)
    if (s.size() < 4)
      throw std::invalid_argument("dominant_frequency_hz: expected at least 4 samples, got " +
                                  std::to_string(s.size()));
  constexpr double kStepHz = 0.01;
  double best_hz = min_hz, best_power = -1;
  for (double f = min_hz; f <= max_hz + 1e-12; f += kStepHz) {
    double power = 0;
    for (const Eigen::VectorXd& s : signals) {
      const double mean = s.mean();
      std::complex<double> sum = 0;
      for (Eigen::Index t = 0; t < s.size(); ++t)
        sum += (s(t) - mean) * std::polar(1.0, -2 * std::numbers::pi * f * frame_time_s * t);
      power += std::norm(sum);
    }
    if (power > best_power) {
      best_power = power;
      best_hz = f;
    }
  }
  return best_hz;
}

}  // namespace locoid
