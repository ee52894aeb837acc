#include "suite/cases/builders.hpp"

#include <chrono>
#include <cmath>
#include <random>
#include <utility>

#include "metrics/model_scores.hpp"
#include "reference/ident/concatenate.hpp"
#include "reference/ident/eigenvalues.hpp"
#include "suite/elapsed.hpp"
#include "suite/results/score_json.hpp"
#include "suite/runner.hpp"

namespace locoid::suite {
namespace {

Eigen::VectorXcd poles(const Eigen::MatrixXd& A) {
  if (A.size() == 0) return {};
  return eigenvalues(A);
}

/// The samples per experiment when all experiments have the same length.
std::optional<Eigen::Index> common_length(std::span<const Experiment> experiments) {
  for (const Experiment& e : experiments)
    if (e.samples() != experiments.front().samples()) return std::nullopt;
  return experiments.front().samples();
}

/// The scores of one run, prefixed "label.". A run that gave no model (`result` null) adds each
/// as NaN, so that what a case derives from them (ratios, slopes, gains) comes out NaN, not
/// computed from a missing entry's 0.
void add_run_scores(std::map<std::string, double>& scores,
                    const std::string& label,
                    const std::optional<StateSpaceModel>& truth,
                    const IdentifyResult* result,
                    const metrics::ModelScores* s,
                    bool has_fit) {
  const std::string prefix = label.empty() ? "" : label + ".";
  const double nan = std::numeric_limits<double>::quiet_NaN();
  auto put = [&](const std::string& key, auto value) {
    scores[prefix + key] = result == nullptr ? nan : static_cast<double>(value());
  };
  if (truth) {
    put("markov_rel_error", [&] { return s->markov_rel_error.value_or(nan); });
    put("hinf_rel_error", [&] { return s->hinf_rel_error.value_or(nan); });
    put("eig_match_error", [&] { return s->eig_match_error.value_or(nan); });
    put("max_principal_angle_deg", [&] { return s->max_principal_angle_deg.value_or(nan); });
    put("order_error",
        [&] { return std::abs(static_cast<double>(result->order - truth->states())); });
  }
  put("spectral_radius", [&] { return s->spectral_radius; });
  if (has_fit) {
    put("fit_percent_mean", [&] { return s->fit.fit_percent_mean; });
    put("fit_percent_min", [&] { return s->fit.fit_percent_min; });
    put("vaf_percent_mean", [&] { return s->fit.vaf_percent_mean; });
  }
  put("order", [&] { return static_cast<double>(result->order); });
  put("d_max_abs",
      [&] { return result->model.D.size() == 0 ? 0.0 : result->model.D.cwiseAbs().maxCoeff(); });
}

}  // namespace

Problem make_problem(std::uint64_t system_seed,
                     std::uint64_t data_seed,
                     const synthetic::SystemSpec& system,
                     const synthetic::ExperimentSpec& spec) {
  std::mt19937_64 system_rng(system_seed);
  std::mt19937_64 data_rng(data_seed);
  Problem problem;
  problem.truth = synthetic::random_system(system_rng, system);
  problem.data = synthetic::simulate_experiments(problem.truth, data_rng, spec);
  return problem;
}

IdentifyOptions with_order(Eigen::Index order) {
  IdentifyOptions options;
  options.order = order;
  return options;
}

bool uses_reference_only_options(const IdentifyOptions& o) {
  const IdentifyOptions d;
  return o.order_rule != d.order_rule || o.feedthrough != d.feedthrough || o.bd != d.bd ||
         o.x0 != d.x0 || o.remove_operating_point != d.remove_operating_point ||
         o.rfactor != d.rfactor || o.stability != d.stability ||
         o.stability_margin != d.stability_margin;
}

RunRecord run_variant(const Implementation& implementation,
                      const std::optional<StateSpaceModel>& truth,
                      std::span<const Experiment> experiments,
                      const Variant& variant,
                      std::map<std::string, double>& scores) {
  RunRecord record;
  record.label = variant.label;
  const auto start = std::chrono::steady_clock::now();
  Identification identification;
  try {
    identification = implementation.identify(experiments, variant.options);
  } catch (const std::exception& e) {
    // This run gave no model; the case keeps its other runs (its scores stay absent, so the
    // thresholds that need them miss; the runner reports the run as the error it was).
    const auto* run_error = dynamic_cast<const RunError*>(&e);
    record.end = is_internal_error(e)                           ? RunEnd::kInternalError
                 : run_error != nullptr && run_error->timed_out ? RunEnd::kTimedOut
                                                                : RunEnd::kFailed;
    record.status = to_string(record.end);
    record.status_source = "suite";
    record.message = e.what();
    if (run_error != nullptr) {
      record.rerun_command = run_error->rerun_command;
      record.kept_dir = run_error->kept_dir;
    }
    record.order = variant.options.order;
    record.block_rows = variant.options.block_rows;
    record.wall_seconds = record.identify_seconds = seconds_since(start);
    record.samples = common_length(experiments);
    add_run_scores(scores, variant.label, truth, nullptr, nullptr, true);
    return record;
  }
  const double wall = seconds_since(start);
  const IdentifyResult& result = identification.result;

  // Without one x0 per experiment (an implementation may give none) there is no fit to score.
  const bool has_fit = result.x0.size() == experiments.size();
  const std::vector<Eigen::VectorXd> x0 =
      has_fit ? result.x0
              : std::vector<Eigen::VectorXd>(experiments.size(),
                                             Eigen::VectorXd::Zero(result.model.states()));
  const metrics::ModelScores s =
      metrics::score_model(truth, result.model, experiments, x0, result.operating_point);

  add_run_scores(scores, variant.label, truth, &result, &s, has_fit);

  record.order = result.order;
  record.block_rows = result.block_rows;
  record.status = identification.status;
  record.status_source = identification.status_source;
  record.message = identification.message;
  record.wall_seconds = identification.wall_seconds.value_or(wall);
  record.identify_seconds = identification.seconds.value_or(record.wall_seconds);
  record.seconds_source = identification.seconds ? identification.seconds_source : "wall";
  record.singular_values = result.singular_values;
  record.singular_values_of = identification.singular_values_of;
  record.method = identification.method;
  record.stage_seconds = identification.stage_seconds;
  record.scores = s;
  record.has_fit = has_fit;
  record.samples = common_length(experiments);
  if (truth) record.poles_true = poles(truth->A);
  record.poles_estimated = poles(result.model.A);
  // The reference fills a report for every method; other implementations leave the default
  // (method none, no solver) and have no stability step to show.
  if (variant.options.stability != StabilityMethod::kAuto ||
      result.stability.method != StabilityMethod::kNone)
    record.stability = result.stability;
  record.model = result.model;
  return record;
}

RunRecord run_variant(const Implementation& implementation,
                      const Problem& problem,
                      const Variant& variant,
                      double snr_db,
                      std::map<std::string, double>& scores) {
  std::vector<Experiment> concatenated;
  std::span<const Experiment> experiments = problem.data.experiments;
  if (variant.concatenate) {
    concatenated.push_back(concatenate(problem.data.experiments));
    experiments = concatenated;
  }
  RunRecord record = run_variant(implementation, problem.truth, experiments, variant, scores);
  record.snr_db = snr_db;
  return record;
}

nlohmann::json system_json(std::uint64_t seed,
                           const synthetic::SystemSpec& system,
                           const synthetic::ExperimentSpec& spec) {
  return {{"seed", seed},
          {"n", system.n},
          {"m", system.m},
          {"p", system.p},
          {"pole_radius", {system.min_pole_radius, system.max_pole_radius}},
          {"feedthrough", system.feedthrough},
          {"experiments", spec.experiments},
          {"samples", {spec.samples_min, spec.samples_max}},
          {"input", to_string(spec.input)},
          {"snr_db", number_or_null(spec.snr_db)}};  // null: no noise
}

nlohmann::json options_json(const IdentifyOptions& o) {
  return {{"order", o.order == 0 ? nlohmann::json("auto") : nlohmann::json(o.order)},
          {"block_rows", o.block_rows == 0 ? nlohmann::json("auto") : nlohmann::json(o.block_rows)},
          {"order_rule", to_string(o.order_rule)},
          {"feedthrough", o.feedthrough},
          {"bd", to_string(o.bd)},
          {"x0", to_string(o.x0)},
          {"remove_mean", o.remove_operating_point},
          {"rfactor", to_string(o.rfactor)},
          {"stability", to_string(o.stability)}};
}

SuiteCase variants_case(CaseSpec spec) {
  SuiteCase c;
  c.name = std::move(spec.name);
  c.group = std::move(spec.group);
  c.description = std::move(spec.description);
  c.quick = spec.quick;
  c.parameters = system_json(spec.seed, spec.system, spec.experiments);
  for (const Variant& v : spec.variants) {
    nlohmann::json options = options_json(v.options);
    options["concatenate"] = v.concatenate;
    c.parameters["variants"][v.label.empty() ? "default" : v.label] = options;
    c.reference_only = c.reference_only || uses_reference_only_options(v.options);
  }
  c.thresholds = std::move(spec.thresholds);
  if (!c.reference_only && std::isinf(spec.experiments.snr_db))
    for (const Variant& v : spec.variants)
      if (!v.concatenate) {
        c.compared_runs.push_back(v.label);
        c.thresholds.push_back(
            at_most((v.label.empty() ? "" : v.label + ".") + "markov_rel_diff_to_reference",
                    kAgreementTolerance));
      }
  c.reported = std::move(spec.reported);
  c.run = [seed = spec.seed,
           system = spec.system,
           experiments = spec.experiments,
           variants = std::move(spec.variants),
           derive = std::move(spec.derive)](const Implementation& implementation) {
    const Problem problem = make_problem(seed, seed, system, experiments);
    CaseOutcome outcome;
    for (const Variant& v : variants)
      outcome.runs.push_back(
          run_variant(implementation, problem, v, experiments.snr_db, outcome.scores));
    if (derive) derive(outcome.scores);
    return outcome;
  };
  return c;
}

synthetic::SystemSpec system_spec(Eigen::Index n, Eigen::Index m, Eigen::Index p) {
  synthetic::SystemSpec s;
  s.n = n;
  s.m = m;
  s.p = p;
  return s;
}

synthetic::ExperimentSpec experiment_spec(Eigen::Index k,
                                          Eigen::Index samples_min,
                                          Eigen::Index samples_max,
                                          double snr_db) {
  synthetic::ExperimentSpec e;
  e.experiments = k;
  e.samples_min = samples_min;
  e.samples_max = samples_max;
  e.snr_db = snr_db;
  return e;
}

Threshold at_most(std::string score, double max) { return {std::move(score), std::nullopt, max}; }
Threshold at_least(std::string score, double min) { return {std::move(score), min, std::nullopt}; }

}  // namespace locoid::suite
