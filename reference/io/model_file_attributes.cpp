#include "reference/io/model_file_attributes.hpp"

#include <cmath>
#include <cstdint>
#include <iterator>
#include <stdexcept>
#include <string>
#include <variant>

#include "reference/ident/blas_threads.hpp"

namespace locoid::io {

std::vector<std::pair<std::string, double>> stage_seconds(const StageTimes& t) {
  const double values[] = {t.hankel, t.rfactor, t.svd, t.ac, t.bd, t.x0, t.stability, t.total};
  static_assert(std::size(values) == kStageNames.size());
  std::vector<std::pair<std::string, double>> out;
  for (std::size_t k = 0; k < kStageNames.size(); ++k) out.emplace_back(kStageNames[k], values[k]);
  return out;
}

std::map<std::string, double> read_stage_seconds(const Attributes& attributes) {
  std::map<std::string, double> out;
  for (const char* stage : kStageNames) {
    const std::string name = std::string("seconds_") + stage;
    const auto found = attributes.find(name);
    if (found == attributes.end()) continue;
    const double* value = std::get_if<double>(&found->second);
    const std::int64_t* integer = std::get_if<std::int64_t>(&found->second);
    const double seconds = value ? *value : integer ? static_cast<double>(*integer) : NAN;
    if (!(std::isfinite(seconds) && seconds >= 0))
      throw std::runtime_error("/model attribute " + name +
                               ": expected seconds, a finite number >= 0, found " +
                               (std::holds_alternative<std::string>(found->second)
                                    ? "the string '" + std::get<std::string>(found->second) + "'"
                                    : std::to_string(seconds)) +
                               " (hint: leave out the stages the implementation does not time)");
    out[stage] = seconds;
  }
  return out;
}

ModelFile make_model_file(const IdentifyResult& result,
                          const IdentifyOptions& options,
                          double wall_seconds) {
  const StateSpaceModel& m = result.model;
  if (!m.A.allFinite() || !m.B.allFinite() || !m.C.allFinite() || !m.D.allFinite())
    throw std::runtime_error("identification produced a model with NaN or Inf (status " +
                             std::string(to_string(result.status)) + ": " + result.message +
                             "); no model written");
  for (const auto& x0 : result.x0)
    if (!x0.allFinite())
      throw std::runtime_error(
          "identification produced an initial state with NaN or Inf; "
          "no model written");

  ModelFile file;
  file.model = m;
  file.x0 = result.x0;
  file.singular_values = result.singular_values;
  file.implementation = "reference";
  file.seconds = wall_seconds;
  file.operating_point = result.operating_point;
  file.attributes = {
      {"order", static_cast<std::int64_t>(result.order)},
      {"block_rows", static_cast<std::int64_t>(result.block_rows)},
      {"status", std::string(to_string(result.status))},
      {"message", result.message},
      {"condition_ac", result.condition.ac},
      {"condition_bd", result.condition.bd},
      {"condition_x0", result.condition.x0},
      {"rfactor", std::string(to_string(result.rfactor_used))},
      {"rfactor_requested", std::string(to_string(options.rfactor))},
      {"rfactor_note", result.rfactor_note},
      {"stability", std::string(to_string(result.stability.method))},
      {"stability_requested", std::string(to_string(options.stability))},
      {"stability_margin", options.stability_margin},
      {"threads", static_cast<std::int64_t>(options.threads)},
      {"blas_threads", static_cast<std::int64_t>(blas_threads())},
      {"stability_changed", static_cast<std::int64_t>(result.stability.changed ? 1 : 0)},
      {"stability_success", static_cast<std::int64_t>(result.stability.success ? 1 : 0)},
      {"stability_solver", result.stability.solver},
      {"stability_message", result.stability.message},
      {"rho_before", result.stability.rho_before},
      {"rho_after", result.stability.rho_after},
      {"stability_solver_status", result.stability.solver_status},
      {"stability_solver_code", static_cast<std::int64_t>(result.stability.solver_code)},
      {"stability_iterations", static_cast<std::int64_t>(result.stability.iterations)},
      {"stability_cuts", static_cast<std::int64_t>(result.stability.cuts)},
      {"stability_already_stable",
       static_cast<std::int64_t>(result.stability.already_stable ? 1 : 0)},
      {"residual_before", result.stability.residual_before},
      {"residual_after", result.stability.residual_after},
      {"residual_increase", result.stability.residual_increase},
      {"fit_before", result.stability.fit_before},
      {"fit_after", result.stability.fit_after},
      {"fit_increase", result.stability.fit_increase},
      {"order_rule", std::string(to_string(options.order_rule))},
      {"order_requested", static_cast<std::int64_t>(options.order)},
      {"block_rows_requested", static_cast<std::int64_t>(options.block_rows)},
      {"bd_method", std::string(to_string(options.bd))},
      {"x0_method", std::string(to_string(options.x0))},
      {"feedthrough", static_cast<std::int64_t>(options.feedthrough ? 1 : 0)},
      {"remove_mean", static_cast<std::int64_t>(options.remove_operating_point ? 1 : 0)},
  };
  for (const auto& [stage, seconds] : stage_seconds(result.seconds))
    file.attributes["seconds_" + stage] = seconds;
  return file;
}

}  // namespace locoid::io
