/// @file
/// Similarity-invariant scores of an identified model against ground truth and data
/// (../shared/DESIGN.md 6). None of them compares raw matrix entries.
#pragma once

#include <Eigen/Core>
#include <optional>
#include <span>
#include <vector>

#include "reference/ident/sample_source.hpp"
#include "reference/ident/state_space.hpp"

namespace locoid::metrics {

/// Every function throws std::invalid_argument (expected / got / hint) when a model is invalid
/// (validate_model) or when the truth and the estimate differ in m or p. An estimate of order
/// n = 0 is allowed everywhere (its Markov parameters are D, 0, 0, ...).
///
/// Relative errors x / 0 against a truth whose norm is zero are defined as 0 when x = 0 and +inf
/// otherwise.

/// ||H_true - H_est||_F / ||H_true||_F over the first `count` Markov parameters D, CB, CAB, ...
/// (uses locoid::markov_parameters). Throws on m = 0 (the map is empty) or count < 1.
double markov_rel_error(const StateSpaceModel& truth,
                        const StateSpaceModel& estimate,
                        Eigen::Index count = 50);

/// max_w sigma_max(G_true - G_est)(e^{jw}) / max_w sigma_max(G_true)(e^{jw}) on `points`
/// frequencies evenly spaced on [0, pi] (both ends included), G(z) = C (z I - A)^-1 B + D by a
/// complex LU solve per point. The peak is only sampled: a resonance sharper than pi / (points - 1)
/// between grid points is underestimated. Throws on m = 0, points < 2, or a truth with a pole on
/// the grid; an estimate with a pole on the grid gives +inf.
double hinf_rel_error(const StateSpaceModel& truth,
                      const StateSpaceModel& estimate,
                      Eigen::Index points = 512);

/// Eigenvalues of A matched one to one (optimal assignment); max |lambda_true - lambda_est| over
/// the matched pairs. When the orders differ the smaller set is matched and the rest is ignored.
/// The assignment is the bottleneck one (it minimises exactly this maximum; see
/// metrics/detail/assignment.hpp). 0 when both orders are 0; +inf when only one of them is.
double eig_match_error(const StateSpaceModel& truth, const StateSpaceModel& estimate);

/// Largest principal angle (degrees) between the column spaces of the true and estimated
/// extended observability matrices with `block_rows` block rows.
/// Bases are the left singular vectors above rank tolerance max(rows, cols) eps sigma_1. With
/// subspaces of different dimension the angles of the smaller one from the larger are used (so an
/// over-parameterised estimate that contains the true subspace scores 0). The angle is
/// atan2(sigma_max((I - Q2 Q2^T) Q1), sigma_min(Q2^T Q1)): accurate both near 0 and near 90.
/// 0 when both subspaces are {0}; 90 when only one is. Throws on block_rows < 1.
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

/// The norms, means and variances run over all samples of all experiments together, per channel.
/// yhat = y_mean + G(u - u_mean) from x0 (the empty parts of the operating point count as zero);
/// m = 0 uses the free response C A^t x0 (u may then be 0 x N or empty). A channel with zero
/// deviation scores 100 if it is predicted exactly, else -inf.
/// The data are read `chunk_samples` at a time (the state carried from one chunk to the next), so
/// a dataset file (io::DatasetReader) is scored in memory that does not grow with its length; any
/// chunk length gives the same scores to rounding.
/// Throws std::invalid_argument if x0 does not hold one vector of size n per experiment, on
/// no experiments or no samples, on shapes that disagree with the model, or chunk_samples < 1; the
/// source throws on NaN/Inf data (io::DatasetReader: io::FileError naming sample and channel).
FitScores simulation_fit(const StateSpaceModel& model,
                         const SampleSource& data,
                         std::span<const Eigen::VectorXd> x0,
                         const OperatingPoint& operating_point = {},
                         Eigen::Index chunk_samples = kDefaultChunkSamples);

/// The same on experiments in memory (checked first: shapes, NaN/Inf).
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

/// The truth-based scores need the same m and p (else std::invalid_argument); Markov and H-inf stay
/// empty for m = 0. The principal angle uses block_rows = max(n_true, n_est) + 1. The fit is
/// computed only when `experiments` is non-empty (else `fit` keeps its empty defaults).
ModelScores score_model(const std::optional<StateSpaceModel>& truth,
                        const StateSpaceModel& estimate,
                        std::span<const Experiment> experiments,
                        std::span<const Eigen::VectorXd> x0,
                        const OperatingPoint& operating_point = {});

/// The same with the fit read from `data` chunk by chunk (simulation_fit above).
ModelScores score_model(const std::optional<StateSpaceModel>& truth,
                        const StateSpaceModel& estimate,
                        const SampleSource& data,
                        std::span<const Eigen::VectorXd> x0,
                        const OperatingPoint& operating_point = {},
                        Eigen::Index chunk_samples = kDefaultChunkSamples);

}  // namespace locoid::metrics
