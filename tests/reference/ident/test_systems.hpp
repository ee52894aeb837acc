/// @file
/// Shared fixtures of the ident tests: a ground-truth system and its experiments from one seed.
#pragma once

#include <cstdint>
#include <random>

#include "synthetic/random_system.hpp"

namespace locoid::testing {

struct Case {
  StateSpaceModel truth;
  synthetic::SyntheticData data;
};

/// n, m, p system (pole radius <= 0.9) and `experiments` records of unequal lengths
/// [samples, samples + 200] with independent random x0.
inline Case make_case(std::uint64_t seed,
                      Eigen::Index n,
                      Eigen::Index m,
                      Eigen::Index p,
                      Eigen::Index experiments = 4,
                      Eigen::Index samples = 400,
                      double snr_db = std::numeric_limits<double>::infinity()) {
  std::mt19937_64 rng(seed);
  synthetic::SystemSpec system;
  system.n = n;
  system.m = m;
  system.p = p;
  system.max_pole_radius = 0.9;
  Case c;
  c.truth = synthetic::random_system(rng, system);
  synthetic::ExperimentSpec spec;
  spec.experiments = experiments;
  spec.samples_min = samples;
  spec.samples_max = samples + 200;
  spec.snr_db = snr_db;
  c.data = synthetic::simulate_experiments(c.truth, rng, spec);
  return c;
}

}  // namespace locoid::testing
