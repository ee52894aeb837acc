#include "reference/locomotion/gait_oscillator.hpp"

#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <complex>
#include <numbers>
#include <stdexcept>
#include <string>

#include "reference/ident/eigenvalues.hpp"

namespace locoid {

double step_frequency_at(double speed_m_s,
                         double reference_m_s,
                         double reference_hz,
                         double exponent) {
  for (const double v : {speed_m_s, reference_m_s, reference_hz})
    if (!(std::isfinite(v) && v > 0))
      throw std::invalid_argument(
          "step_frequency_at: expected positive speeds and frequency, got " + std::to_string(v) +
          " (hint: a model learned from walks)");
  return reference_hz * std::pow(speed_m_s / reference_m_s, exponent);
}

double bob_amplitude_ratio(double step_m, double reference_step_m) {
  if (!(std::isfinite(step_m) && step_m > 0 && std::isfinite(reference_step_m) &&
        reference_step_m > 0))
    throw std::invalid_argument("bob_amplitude_ratio: expected positive step lengths, got " +
                                std::to_string(step_m) + " and " +
                                std::to_string(reference_step_m));
  const double r = step_m / reference_step_m;
  return r * r;
}

StateSpaceModel sustained_oscillator(const StateSpaceModel& model, double stride_rad, double r) {
  if (!(std::isfinite(r) && r > 0 && std::isfinite(stride_rad) && stride_rad > 0))
    throw std::invalid_argument(
        "sustained_oscillator: expected a frequency ratio > 0 and a stride > 0 rad/frame, got " +
        std::to_string(r) + " and " + std::to_string(stride_rad));
  StateSpaceModel out = model;
  if (model.states() == 0) return out;
  const EigenDecomposition es = eigen_decomposition(model.A);
  if (!es.converged)
    throw std::invalid_argument("sustained_oscillator: the eigen-decomposition of A failed");
  const Eigen::MatrixXcd& V = es.vectors;
  const Eigen::PartialPivLU<Eigen::MatrixXcd> lu(V);
  if (!(std::abs(lu.determinant()) > 1e-12))
    throw std::invalid_argument(
        "sustained_oscillator: A is not diagonalizable (its eigenvectors are singular)");
  Eigen::VectorXcd lambda = es.values;
  // Below this |imaginary part| an eigenvalue is real (Eigen returns exact conjugate pairs).
  constexpr double kRealTolerance = 1e-12;
  for (Eigen::Index k = 0; k < lambda.size(); ++k) {
    const std::complex<double> l = lambda(k);
    const double w = std::arg(l);
    const double h = std::round(std::abs(w) / stride_rad);
    if (std::abs(l.imag()) <= kRealTolerance || h == 0) {
      // Not the gait: kept, but never growing (a slow mode of |lambda| 1.02 in the active walks'
      // zig-zag model carried the pelvis 0.5 m off a straight path within 7 s).
      if (std::abs(l.imag()) <= kRealTolerance)
        lambda(k) = std::clamp(l.real(), -1.0, 1.0);
      else if (std::abs(l) > 1)
        lambda(k) = l / std::abs(l);
      continue;
    }
    const double w_new = std::copysign(h * r * stride_rad, w);
    if (!(std::abs(w_new) < std::numbers::pi))
      throw std::invalid_argument(
          "sustained_oscillator: harmonic " + std::to_string(static_cast<int>(h)) +
          " of the stride at " + std::to_string(r * stride_rad) +
          " rad/frame passes the Nyquist frequency (hint: a lower speed, or learn at a higher "
          "frame rate)");
    lambda(k) = std::polar(1.0, w_new);
  }
  out.A = (V * lambda.asDiagonal() * lu.inverse()).real();
  return out;
}

}  // namespace locoid
