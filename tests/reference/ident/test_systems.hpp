/// @file
/// Shared fixtures of the ident tests: a ground-truth system and its experiments from one seed.
#pragma once

#include <cstdint>
#include <limits>
#include <random>

#include "reference/ident/identify.hpp"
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
  synthetic::SystemSpec system;
  system.n = n;
  system.m = m;
  system.p = p;
  system.max_pole_radius = 0.9;
  synthetic::ExperimentSpec spec;
  spec.experiments = experiments;
  spec.samples_min = samples;
  spec.samples_max = samples + 200;
  spec.snr_db = snr_db;
  Case c;
  c.data = synthetic::random_problem(seed, system, spec);
  c.truth = c.data.truth;
  return c;
}

/// The options the chunked-read and the several-rank tests identify a 4-state case with: order 4,
/// s = 8, the given R factor, operating point and chunk length.
inline IdentifyOptions order4_options(RFactorStrategy rfactor,
                                      bool remove_mean,
                                      Eigen::Index chunk_samples) {
  IdentifyOptions options;
  options.order = 4;
  options.block_rows = 8;
  options.rfactor = rfactor;
  options.remove_operating_point = remove_mean;
  options.chunk_samples = chunk_samples;
  return options;
}

}  // namespace locoid::testing
