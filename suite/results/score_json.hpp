/// @file
/// JSON spelling of model scores, shared by `locoid score` and the suite's results.json.
/// JSON has no NaN or Inf: such values, and scores that cannot be computed, become null.
#pragma once

#include <Eigen/Core>
#include <nlohmann/json.hpp>
#include <optional>

#include "metrics/model_scores.hpp"

namespace locoid::suite {

/// The number, or null when it is NaN or Inf.
nlohmann::json number_or_null(double value);
nlohmann::json number_or_null(const std::optional<double>& value);

/// A JSON array of the entries (each number_or_null).
nlohmann::json vector_json(const Eigen::Ref<const Eigen::VectorXd>& values);

/// markov_rel_error, hinf_rel_error, eig_match_error, max_principal_angle_deg (null without a
/// truth), spectral_radius; fit_percent_mean, fit_percent_min, vaf_percent_mean and the
/// per-channel fit_percent, vaf_percent (null when `fit` is empty: no x0 to simulate from).
nlohmann::json scores_json(const metrics::ModelScores& scores, bool has_fit);

}  // namespace locoid::suite
