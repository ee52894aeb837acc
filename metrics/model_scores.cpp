#include "metrics/model_scores.hpp"

#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <complex>
#include <limits>
#include <numbers>
#include <stdexcept>
#include <string>

#include "metrics/detail/assignment.hpp"
#include "reference/ident/eigenvalues.hpp"
#include "reference/ident/singular_values.hpp"

namespace locoid::metrics {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

/// Both models valid, with the same m and p.
void check_pair(const char* who, const StateSpaceModel& truth, const StateSpaceModel& estimate) {
  const std::string w = who;
  validate_model(truth, w + ": truth");
  validate_model(estimate, w + ": estimate");
  if (truth.inputs() != estimate.inputs() || truth.outputs() != estimate.outputs())
    throw std::invalid_argument(
        w + ": expected the estimate to have the truth's " + std::to_string(truth.inputs()) +
        " inputs and " + std::to_string(truth.outputs()) + " outputs, got " +
        std::to_string(estimate.inputs()) + " inputs and " + std::to_string(estimate.outputs()) +
        " outputs (hint: models of different data cannot be compared)");
}

void check_has_inputs(const char* who, const StateSpaceModel& truth) {
  if (truth.inputs() == 0)
    throw std::invalid_argument(std::string(who) +
                                ": expected a model with m >= 1 inputs, got m = 0 (hint: the "
                                "input-output map of an output-only model is empty; score it with "
                                "eig_match_error, max_principal_angle_deg and simulation_fit)");
}

/// ||delta|| / ||reference||; 0 / 0 = 0 and x / 0 = inf for x > 0.
double relative(double delta, double reference) {
  if (reference > 0) return delta / reference;
  return delta > 0 ? kInf : 0.0;
}

/// G(z) = C (z I - A)^-1 B + D by an LU solve; non-finite when z is (numerically) a pole.
Eigen::MatrixXcd frequency_response(const StateSpaceModel& model, std::complex<double> z) {
  const Eigen::Index n = model.states();
  Eigen::MatrixXcd G = model.D.cast<std::complex<double>>();
  if (n == 0) return G;
  Eigen::MatrixXcd zI_A = -model.A.cast<std::complex<double>>();
  zI_A.diagonal().array() += z;
  const Eigen::PartialPivLU<Eigen::MatrixXcd> lu(zI_A);
  G.noalias() +=
      model.C.cast<std::complex<double>>() * lu.solve(model.B.cast<std::complex<double>>());
  return G;
}

double sigma_max(const Eigen::MatrixXcd& G) {
  if (G.size() == 0) return 0.0;
  if (!G.allFinite()) return kInf;
  return singular_values(G)(0);
}

}  // namespace

double markov_rel_error(const StateSpaceModel& truth,
                        const StateSpaceModel& estimate,
                        Eigen::Index count) {
  check_pair("markov_rel_error", truth, estimate);
  check_has_inputs("markov_rel_error", truth);
  if (count < 1)
    throw std::invalid_argument("markov_rel_error: count: expected >= 1, got " +
                                std::to_string(count) + " (hint: 1 compares D only)");
  const Eigen::MatrixXd H_true = markov_parameters(truth, count);
  const Eigen::MatrixXd H_est = markov_parameters(estimate, count);
  return relative((H_true - H_est).norm(), H_true.norm());
}

double hinf_rel_error(const StateSpaceModel& truth,
                      const StateSpaceModel& estimate,
                      Eigen::Index points) {
  check_pair("hinf_rel_error", truth, estimate);
  check_has_inputs("hinf_rel_error", truth);
  if (points < 2)
    throw std::invalid_argument("hinf_rel_error: points: expected >= 2, got " +
                                std::to_string(points) + " (hint: the grid includes 0 and pi)");
  double peak_true = 0, peak_delta = 0;
  for (Eigen::Index k = 0; k < points; ++k) {
    const double w = std::numbers::pi * static_cast<double>(k) / static_cast<double>(points - 1);
    const std::complex<double> z = std::polar(1.0, w);
    const Eigen::MatrixXcd G_true = frequency_response(truth, z);
    if (!G_true.allFinite())
      throw std::invalid_argument(
          "hinf_rel_error: expected a truth without poles on the unit-circle grid, got a singular "
          "z I - A at w = " +
          std::to_string(w) + " rad/sample (hint: the H-infinity norm is infinite there)");
    peak_true = std::max(peak_true, sigma_max(G_true));
    peak_delta = std::max(peak_delta, sigma_max(G_true - frequency_response(estimate, z)));
  }
  return relative(peak_delta, peak_true);
}

double eig_match_error(const StateSpaceModel& truth, const StateSpaceModel& estimate) {
  check_pair("eig_match_error", truth, estimate);
  Eigen::VectorXcd a = eigenvalues(truth.A), b = eigenvalues(estimate.A);
  if (a.size() > b.size()) a.swap(b);
  if (a.size() == 0) return b.size() == 0 ? 0.0 : kInf;
  Eigen::MatrixXd cost(a.size(), b.size());
  for (Eigen::Index i = 0; i < a.size(); ++i)
    for (Eigen::Index j = 0; j < b.size(); ++j) cost(i, j) = std::abs(a(i) - b(j));
  return detail::bottleneck_assignment(cost);
}

double max_principal_angle_deg(const StateSpaceModel& truth,
                               const StateSpaceModel& estimate,
                               Eigen::Index block_rows) {
  check_pair("max_principal_angle_deg", truth, estimate);
  if (block_rows < 1)
    throw std::invalid_argument("max_principal_angle_deg: block_rows: expected >= 1, got " +
                                std::to_string(block_rows) +
                                " (hint: use s >= n so that the subspace has dimension n)");
  Eigen::MatrixXd Q1 = column_space_basis(observability_matrix(truth, block_rows));
  Eigen::MatrixXd Q2 = column_space_basis(observability_matrix(estimate, block_rows));
  if (Q1.cols() > Q2.cols()) Q1.swap(Q2);
  if (Q1.cols() == 0) return Q2.cols() == 0 ? 0.0 : 90.0;
  // Largest angle theta of span Q1 from span Q2: sin = ||(I - Q2 Q2^T) Q1||_2, cos = the smallest
  // singular value of Q2^T Q1 (Golub & Van Loan, 4th ed., section 6.4.3). atan2 of the two is
  // accurate near 0 (where acos of the cosine alone loses half the digits) and near 90 degrees.
  const Eigen::MatrixXd cosines = Q2.transpose() * Q1;
  const Eigen::MatrixXd residual = Q1 - Q2 * cosines;
  const double sin_max = singular_values(residual)(0);
  const Eigen::VectorXd cos_sv = singular_values(cosines);
  const double cos_min = cos_sv(cos_sv.size() - 1);
  return std::atan2(sin_max, cos_min) * 180.0 / std::numbers::pi;
}

namespace {

// Everything but the fit.
ModelScores model_scores(const std::optional<StateSpaceModel>& truth,
                         const StateSpaceModel& estimate) {
  validate_model(estimate, "score_model: estimate");
  ModelScores scores;
  scores.spectral_radius = spectral_radius(estimate.A);
  if (truth) {
    check_pair("score_model", *truth, estimate);
    if (truth->inputs() > 0) {
      scores.markov_rel_error = markov_rel_error(*truth, estimate);
      scores.hinf_rel_error = hinf_rel_error(*truth, estimate);
    }
    scores.eig_match_error = eig_match_error(*truth, estimate);
    scores.max_principal_angle_deg =
        max_principal_angle_deg(*truth, estimate, std::max(truth->states(), estimate.states()) + 1);
  }
  return scores;
}

}  // namespace

ModelScores score_model(const std::optional<StateSpaceModel>& truth,
                        const StateSpaceModel& estimate,
                        std::span<const Experiment> experiments,
                        std::span<const Eigen::VectorXd> x0,
                        const OperatingPoint& operating_point) {
  ModelScores scores = model_scores(truth, estimate);
  if (!experiments.empty()) scores.fit = simulation_fit(estimate, experiments, x0, operating_point);
  return scores;
}

ModelScores score_model(const std::optional<StateSpaceModel>& truth,
                        const StateSpaceModel& estimate,
                        const SampleSource& data,
                        std::span<const Eigen::VectorXd> x0,
                        const OperatingPoint& operating_point,
                        Eigen::Index chunk_samples) {
  ModelScores scores = model_scores(truth, estimate);
  scores.fit = simulation_fit(estimate, data, x0, operating_point, chunk_samples);
  return scores;
}

}  // namespace locoid::metrics
