#include "suite/results/score_json.hpp"

#include <cmath>

namespace locoid::suite {

nlohmann::json number_or_null(double value) {
  return std::isfinite(value) ? nlohmann::json(value) : nlohmann::json(nullptr);
}

nlohmann::json number_or_null(const std::optional<double>& value) {
  return value ? number_or_null(*value) : nlohmann::json(nullptr);
}

nlohmann::json vector_json(const Eigen::Ref<const Eigen::VectorXd>& values) {
  nlohmann::json array = nlohmann::json::array();
  for (Eigen::Index i = 0; i < values.size(); ++i) array.push_back(number_or_null(values(i)));
  return array;
}

nlohmann::json scores_json(const metrics::ModelScores& scores, bool has_fit) {
  nlohmann::json j;
  j["markov_rel_error"] = number_or_null(scores.markov_rel_error);
  j["hinf_rel_error"] = number_or_null(scores.hinf_rel_error);
  j["eig_match_error"] = number_or_null(scores.eig_match_error);
  j["max_principal_angle_deg"] = number_or_null(scores.max_principal_angle_deg);
  j["spectral_radius"] = number_or_null(scores.spectral_radius);
  const nlohmann::json null(nullptr);
  j["fit_percent_mean"] = has_fit ? number_or_null(scores.fit.fit_percent_mean) : null;
  j["fit_percent_min"] = has_fit ? number_or_null(scores.fit.fit_percent_min) : null;
  j["vaf_percent_mean"] = has_fit ? number_or_null(scores.fit.vaf_percent_mean) : null;
  j["fit_percent"] = has_fit ? vector_json(scores.fit.fit_percent) : null;
  j["vaf_percent"] = has_fit ? vector_json(scores.fit.vaf_percent) : null;
  return j;
}

}  // namespace locoid::suite
