/// @file
/// Ground-truth LTI systems and experiments for testing identifiers. Everything is drawn from an
/// explicit, seeded std::mt19937_64 so a case is reproduced by its seed alone.
#pragma once

#include <Eigen/Core>
#include <limits>
#include <random>
#include <vector>

#include "reference/ident/state_space.hpp"

namespace locoid::synthetic {

struct SystemSpec {
  Eigen::Index n = 4, m = 2, p = 3;
  double max_pole_radius = 0.95;  ///< every pole has |z| <= this (may be >= 1 for unstable tests)
  double min_pole_radius = 0.3;   ///< pole moduli are spread uniformly in [min, max]
  double complex_fraction = 0.5;  ///< fraction of poles placed in complex-conjugate pairs
  bool feedthrough = true;        ///< false gives D = 0
  double state_basis_condition = 10.0;  ///< condition number of the similarity T in A = T J T^-1
};

/// A random system with exactly the requested pole layout, controllable and observable.
/// Throws std::invalid_argument on n < 1, m < 0, p < 1, radii outside (0, inf) or min > max.
StateSpaceModel random_system(std::mt19937_64& rng, const SystemSpec& spec);

enum class InputKind { kWhiteGaussian, kPrbs, kMultisine, kLowPass };

/// An m x N input signal of unit variance per channel.
Eigen::MatrixXd make_input(std::mt19937_64& rng, InputKind kind, Eigen::Index m, Eigen::Index N);

struct ExperimentSpec {
  Eigen::Index experiments = 3;
  Eigen::Index samples_min = 400;  ///< N_j drawn uniformly in [samples_min, samples_max]
  Eigen::Index samples_max = 400;
  InputKind input = InputKind::kWhiteGaussian;
  double snr_db = std::numeric_limits<double>::infinity();  ///< per output channel; inf = no noise
  double x0_scale = 1.0;  ///< x0 ~ N(0, x0_scale^2 I) independently per experiment
};

/// Experiments of a known system, with what they were made from.
struct SyntheticData {
  std::vector<Experiment> experiments;  ///< y with noise (if any)
  std::vector<Eigen::VectorXd> x0;      ///< the true initial states
  std::vector<Eigen::MatrixXd> y_clean; ///< noise-free outputs, p x N_j
};

/// Simulates spec.experiments records of `truth`, adding white output noise so that each channel
/// has the given SNR (10 log10 of signal power over noise power, per channel and experiment).
SyntheticData simulate_experiments(const StateSpaceModel& truth,
                                   std::mt19937_64& rng,
                                   const ExperimentSpec& spec);

/// Output-only data: a sum of sinusoids with the given frequencies (rad/sample) and per-sample
/// decay factors (1 = constant amplitude), p channels with random phases and mixing.
SyntheticData sinusoid_experiments(std::mt19937_64& rng,
                                   const std::vector<double>& frequencies_rad,
                                   const std::vector<double>& decay,
                                   Eigen::Index p,
                                   const ExperimentSpec& spec);

const char* to_string(InputKind kind);

}  // namespace locoid::synthetic
