#include "suite/results/results_json.hpp"

#include <unistd.h>

#include <array>
#include <complex>
#include <cstdlib>
#include <ctime>
#include <thread>

#include "reference/ident/blas_threads.hpp"
#include "reference/io/model_file_attributes.hpp"
#include "suite/results/score_json.hpp"
#include "suite/results/verdict_counts.hpp"

namespace locoid::suite {
namespace {

nlohmann::json optional_bound(const std::optional<double>& bound) {
  return bound ? nlohmann::json(*bound) : nlohmann::json(nullptr);
}

/// Every stage of io::kStageNames: its seconds, or null where the implementation reports none.
nlohmann::json stage_json(const StageSeconds& seconds) {
  nlohmann::json out = nlohmann::json::object();
  for (const char* stage : io::kStageNames) {
    const auto found = seconds.find(stage);
    out[stage] = found == seconds.end() ? nlohmann::json(nullptr) : nlohmann::json(found->second);
  }
  return out;
}

nlohmann::json poles_json(const Eigen::VectorXcd& poles) {
  nlohmann::json out = nlohmann::json::array();
  for (const std::complex<double>& z : poles) out.push_back({z.real(), z.imag()});
  return out;
}

nlohmann::json stability_json(const StabilityReport& r) {
  return {{"method", to_string(r.method)},
          {"rho_before", number_or_null(r.rho_before)},
          {"rho_after", number_or_null(r.rho_after)},
          {"fit_before", number_or_null(r.fit_before)},
          {"fit_after", number_or_null(r.fit_after)},
          {"iterations", r.iterations},
          {"status", r.success ? (r.changed ? "enforced" : "unchanged") : "failed"},
          {"message", r.message}};
}

nlohmann::json run_json(const RunRecord& run) {
  const bool completed = run.end == RunEnd::kCompleted;
  nlohmann::json out = {
      {"label", run.label},
      {"order", run.order},
      {"block_rows", run.block_rows},
      {"status", run.status},
      {"status_source", run.status_source},
      {"message", run.message},
      {"end", to_string(run.end)},
      {"seconds", run.identify_seconds},
      {"seconds_source", run.seconds_source},
      {"wall_seconds", run.wall_seconds},
      {"singular_values", vector_json(run.singular_values)},
      {"singular_values_of", run.singular_values_of},
      {"method", run.method},
      {"stage_seconds", stage_json(run.stage_seconds)},
      {"scores", completed ? scores_json(run.scores, run.has_fit) : nlohmann::json(nullptr)}};
  if (!run.kept_dir.empty()) {
    out["kept_dir"] = run.kept_dir;
    out["rerun_command"] = run.rerun_command;
  }
  if (run.samples) out["samples"] = *run.samples;
  if (run.snr_db) out["snr_db"] = number_or_null(*run.snr_db);  // null: noise-free
  if (run.poles_true.size() > 0) out["poles_true"] = poles_json(run.poles_true);
  if (run.poles_estimated.size() > 0 || run.poles_true.size() > 0)
    out["poles_estimated"] = poles_json(run.poles_estimated);
  if (run.stability) out["stability"] = stability_json(*run.stability);
  return out;
}

nlohmann::json implementation_json(const ImplementationResult& r) {
  nlohmann::json scores = nlohmann::json::object();
  for (const auto& [name, value] : r.outcome.scores) scores[name] = number_or_null(value);
  nlohmann::json runs = nlohmann::json::array();
  for (const RunRecord& run : r.outcome.runs) runs.push_back(run_json(run));
  nlohmann::json not_comparable = nlohmann::json::object();
  for (const auto& [score, why] : r.outcome.not_comparable) not_comparable[score] = why;
  nlohmann::json out = {{"implementation", r.implementation},
                        {"verdict", to_string(r.verdict)},
                        {"passed", r.passed},
                        {"not_comparable", not_comparable},
                        {"judged", r.judged},
                        {"end", to_string(r.end)},
                        {"message", r.message},
                        {"failures", r.failures},
                        {"errors", r.errors},
                        {"seconds", r.seconds},
                        {"scores", scores},
                        {"runs", runs},
                        {"stderr", r.stderr_text}};
  if (!r.outcome.plots.is_null()) out["plots"] = r.outcome.plots;
  return out;
}

nlohmann::json case_json(const CaseResult& result) {
  const SuiteCase& c = *result.suite_case;
  nlohmann::json thresholds = nlohmann::json::array();
  for (const Threshold& t : c.thresholds)
    thresholds.push_back(
        {{"score", t.score}, {"min", optional_bound(t.min)}, {"max", optional_bound(t.max)}});
  nlohmann::json implementations = nlohmann::json::array();
  for (const ImplementationResult& r : result.implementations)
    implementations.push_back(implementation_json(r));
  nlohmann::json not_run = nlohmann::json::array();
  for (const NotRun& n : result.not_run)
    not_run.push_back(
        {{"implementation", n.implementation}, {"judged", n.judged}, {"reason", n.reason}});
  nlohmann::json measures = nlohmann::json::object();
  for (const auto& [score, what] : c.measures) measures[score] = what;
  return {{"name", c.name},
          {"group", c.group},
          {"description", c.description},
          {"quick", c.quick},
          {"parameters", c.parameters},
          {"thresholds", thresholds},
          {"reported", c.reported},
          {"measures", measures},
          {"reference_only", c.reference_only},
          {"applies_to", result.applies_to},
          {"verdict", to_string(result.verdict)},
          {"passed", result.passed},
          {"all_passed", result.all_passed},
          {"implementations", implementations},
          {"not_run", not_run}};
}

}  // namespace

nlohmann::json machine_json() {
  std::array<char, 256> host{};
  if (::gethostname(host.data(), host.size() - 1) != 0) host[0] = '\0';
  const char* threads = std::getenv("OPENBLAS_NUM_THREADS");
  const std::time_t now = std::time(nullptr);
  std::tm utc{};
  ::gmtime_r(&now, &utc);
  std::array<char, 32> date{};
  std::strftime(date.data(), date.size(), "%Y-%m-%dT%H:%M:%SZ", &utc);
  return {{"hostname", std::string(host.data())},
          {"nproc", std::thread::hardware_concurrency()},
          {"openblas_num_threads", threads ? nlohmann::json(threads) : nlohmann::json(nullptr)},
          {"blas_threads", blas_threads()},
          {"date_utc", std::string(date.data())},
          {"compiler", __VERSION__}};
}

nlohmann::json results_json(const std::vector<CaseResult>& results, const SuiteRunInfo& info) {
  nlohmann::json cases = nlohmann::json::array();
  std::size_t passed = 0, not_run = 0;
  // Per comparison implementation, the cases it failed: reported, not judged.
  nlohmann::json comparison_failures = nlohmann::json::object();
  for (const CaseResult& r : results) {
    cases.push_back(case_json(r));
    passed += r.verdict == Verdict::kPassed ? 1 : 0;
    not_run += r.verdict == Verdict::kNotRun ? 1 : 0;
    for (const ImplementationResult& i : r.implementations)
      if (!i.judged && !i.passed)
        comparison_failures[i.implementation].push_back(r.suite_case->name);
  }
  nlohmann::json implementations = nlohmann::json::array();
  std::vector<std::string> names;
  for (const Implementation& i : info.implementations) {
    names.push_back(i.name);
    implementations.push_back(
        {{"name", i.name},
         {"command", i.command.empty() ? nlohmann::json(nullptr) : nlohmann::json(i.command)}});
  }
  nlohmann::json counts = nlohmann::json::array();
  for (const VerdictCounts& v : count_verdicts(results, names, info.judged))
    counts.push_back({{"name", v.implementation},
                      {"judged", v.judged},
                      {"passed", v.passed},
                      {"missed", v.missed},
                      {"errored", v.errored},
                      {"not_run", v.not_run},
                      {"not_run_reasons", v.not_run_reasons}});
  return {
      {"schema", "locoid-suite-results"},
      {"schema_version", kResultsSchemaVersion},
      {"generated_by", "locoid suite"},
      {"machine", machine_json()},
      {"run",
       {{"quick", info.quick},
        {"cases_pattern", info.cases_pattern},
        {"seconds", info.seconds},
        {"implementations", implementations},
        {"data_dir",
         info.data_dir.empty() ? nlohmann::json(nullptr) : nlohmann::json(info.data_dir)},
        {"impl_timeout_seconds", info.impl_timeout_seconds},
        {"judged", info.judged},
        {"keep_failed",
         info.keep_failed.empty() ? nlohmann::json(nullptr) : nlohmann::json(info.keep_failed)}}},
      {"baseline", info.baseline},
      {"summary",
       {{"cases", results.size()},
        {"passed", passed},
        {"failed", results.size() - passed - not_run},
        {"not_run", not_run},
        {"judged", info.judged},
        {"implementations", counts},
        {"comparison_failures", comparison_failures}}},
      {"cases", cases}};
}

}  // namespace locoid::suite
