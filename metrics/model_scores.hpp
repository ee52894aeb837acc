/// @file
/// Similarity-invariant scores of an identified model against ground truth and data (DESIGN.md 6).
/// None of them compares raw matrix entries.
#pragma once

#include <Eigen/Core>
#include <optional>
#include <span>
#include <vector>

#include "reference/ident/state_space.hpp"

namespace locoid::metrics {

/// ||H_true - H_est||_F / ||H_true||_F over the first `count` Markov parameters D, CB, CAB, ...
double markov_rel_error(const StateSpaceModel& truth,
                        const StateSpaceModel& estimate,
                        Eigen::Index count = 50);

/// max_w sigma_max(G_true - G_est)(e^{jw}) / max_w sigma_max(G_true)(e^{jw}) on `points` frequencies
/// evenly spaced on [0, pi].
double hinf_rel_error(const StateSpaceModel& truth,
                      const StateSpaceModel& estimate,
                      Eigen::Index points = 512);

/// Eigenvalues of A matched one to one (optimal assignment); max |lambda_true - lambda_est| over
/// the matched pairs. When the orders differ the smaller set is matched and the rest is ignored.
double eig_match_error(const StateSpaceModel& truth, const StateSpaceModel& estimate);

/// Largest principal angle (degrees) between the column spaces of the true and estimated
/// extended observability matrices with `block_rows` block rows.
double max_principal_angle_deg(const StateSpaceModel& truth,
                               const StateSpaceModel& estimate,
                               Eigen::Index block_rows);

/// Simulation fit 100 (1 - ||y - yhat|| / ||y - mean y||) and VAF 100 (1 - var(y - yhat)/var(y))
/// per output channel, over all experiments with each experiment's own x0.
struct FitScores {
  Eigen::VectorXd fit_percent;  ///< per output channel
  Eigen::VectorXd vaf_percent;  ///< per output channel
  double fit_percent_mean = 0, fit_percent_min = 0, vaf_percent_mean = 0;
};

/// Throws std::invalid_argument if x0 does not hold one vector of size n per experiment.
FitScores simulation_fit(const StateSpaceModel& model,
                         std::span<const Experiment> experiments,
                         std::span<const Eigen::VectorXd> x0,
                         const OperatingPoint& operating_point = {});

/// Everything `locoid score` prints. The truth-based scores are empty without a truth.
struct ModelScores {
  std::optional<double> markov_rel_error, hinf_rel_error, eig_match_error, max_principal_angle_deg;
  double spectral_radius = 0;
  FitScores fit;
};

ModelScores score_model(const std::optional<StateSpaceModel>& truth,
                        const StateSpaceModel& estimate,
                        std::span<const Experiment> experiments,
                        std::span<const Eigen::VectorXd> x0,
                        const OperatingPoint& operating_point = {});

}  // namespace locoid::metrics
