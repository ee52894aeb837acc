#include <cmath>
#include <numbers>
#include <random>
#include <stdexcept>
#include <string>

#include "reference/locomotion/gait_oscillator.hpp"
#include "synthetic/detail/random.hpp"
#include "synthetic/walker.hpp"

namespace locoid::synthetic {

std::vector<WalkerParams> random_walker_params(int trials, std::uint64_t seed) {
  if (trials < 0)
    throw std::invalid_argument("random_walker_params: expected trials >= 0, got " +
                                std::to_string(trials));
  using synthetic::detail::uniform;
  std::mt19937_64 rng(seed);
  std::vector<WalkerParams> out;
  for (int i = 0; i < trials; ++i) {
    WalkerParams p;
    // Not wider: drawn from 0.7-1.8 m/s, 6 or 8 trials sample the speeds too thinly, and models
    // learned from them walked 1.1 m/s (8 trials, seed 11) and 1.3 m/s (8, seed 5) with the
    // stance toes at 84-132 cm/s.
    p.speed_m_s = uniform(rng, 1.0, 1.6);
    // People lengthen their steps as they walk faster, step length ~ speed^0.42 (Grieve 1968:
    // the relation the model's cadence follows, kStepFrequencySpeedExponent), 0.7 m at 1.3 m/s,
    // here with +-0.04 m of individual variation.
    p.step_length_m = 0.7 * std::pow(p.speed_m_s / 1.3, 1 - kStepFrequencySpeedExponent) +
                      uniform(rng, -0.04, 0.04);
    p.noise_deg = uniform(rng, 0.3, 1.0);
    p.seed = rng();
    p.path.start.position = {uniform(rng, -5, 5), uniform(rng, -5, 5)};
    p.path.start.heading_rad = uniform(rng, -std::numbers::pi, std::numbers::pi);
    // A straight start (the gait settles), then 1 to 3 lines, arcs or smooth Beziers.
    p.path.segments.push_back(LineSegment{uniform(rng, 2, 4)});
    const auto more = synthetic::detail::uniform_index(rng, 1, 3);
    for (Eigen::Index k = 0; k < more; ++k) {
      const auto kind = synthetic::detail::uniform_index(rng, 0, 2);
      const double turn = uniform(rng, 30, 120) * std::numbers::pi / 180 *
                          (synthetic::detail::uniform01(rng) < 0.5 ? -1 : 1);
      if (kind == 0) {
        p.path.segments.push_back(LineSegment{uniform(rng, 2, 5)});
      } else if (kind == 1) {
        p.path.segments.push_back(ArcSegment{uniform(rng, 1.5, 4), turn});
      } else {
        // P1 on the start tangent keeps the heading continuous; P2, P3 bend sideways.
        const double length = uniform(rng, 3, 5), side = uniform(rng, -1.5, 1.5);
        p.path.segments.push_back(BezierSegment{{Eigen::Vector2d(length / 3, 0),
                                                 Eigen::Vector2d(2 * length / 3, side),
                                                 Eigen::Vector2d(length, side)}});
      }
    }
    out.push_back(std::move(p));
  }
  return out;
}

}  // namespace locoid::synthetic
