#include "cli/suite_command.hpp"

#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>
#include <stdexcept>
#include <string>

#include "cli/baseline.hpp"
#include "cli/builtin_implementations.hpp"
#include "cli/external_implementation.hpp"
#include "cli/report_renderer.hpp"
#include "cli/results_json.hpp"
#include "cli/suite_cases.hpp"
#include "cli/suite_runner.hpp"
#include "cli/summary_table.hpp"
#include "reference/io/atomic_file.hpp"

namespace locoid::cli {
namespace {

namespace fs = std::filesystem;

/// ../shared/data beside the source tree (PROVENANCE.md), used when present.
const fs::path kDefaultDataDir = fs::path(LOCOID_SOURCE_DIR) / "../shared/data";

struct SuiteOptions {
  std::string output = "reports/out";
  std::string cases;
  std::vector<std::string> impls;
  std::string data;
  bool no_data = false;
  std::string baseline, save_baseline;
  double impl_timeout = 60;
  bool quick = false;
  bool list = false;
};

void list_cases(const std::vector<const SuiteCase*>& cases) {
  for (const SuiteCase* c : cases)
    std::cout << c->name << (c->quick ? "  [quick]" : "")
              << (c->reference_only ? "  [reference]" : "") << "  " << c->description << '\n';
}

/// The data folder to use, or nullopt (no real-data cases).
std::optional<fs::path> data_dir(const SuiteOptions& o) {
  if (o.no_data) return std::nullopt;
  if (!o.data.empty()) {
    if (!fs::is_directory(o.data))
      throw std::runtime_error("--data " + o.data +
                               ": no such directory (hint: the folder holding daisy/ and mocap/, "
                               "see PROVENANCE.md; --no-data runs without real data)");
    return fs::path(o.data);
  }
  if (fs::is_directory(kDefaultDataDir)) return fs::weakly_canonical(kDefaultDataDir);
  return std::nullopt;
}

std::vector<Implementation> implementations(const SuiteOptions& o) {
  std::vector<Implementation> all = {reference_implementation(), slicot_implementation()};
  for (const std::string& text : o.impls) {
    const ImplementationSpec spec = parse_implementation_spec(text);
    for (const Implementation& i : all)
      if (i.name == spec.name)
        throw std::invalid_argument("--impl " + spec.name + " is given twice");
    all.push_back(external_implementation(spec, o.impl_timeout));
  }
  return all;
}

SuiteProgress terminal_progress() {
  if (::isatty(STDERR_FILENO) != 1) return {};
  return [](std::size_t i,
            std::size_t n,
            const SuiteCase& c,
            const std::string& impl,
            double elapsed) {
    std::fprintf(stderr, "[%zu/%zu] %s  %s  %.1f s\n", i, n, c.name.c_str(), impl.c_str(), elapsed);
  };
}

void run_suite_command(const SuiteOptions& o) {
  if (!(o.impl_timeout > 0))
    throw std::invalid_argument("--impl-timeout: expected seconds > 0, got " +
                                std::to_string(o.impl_timeout));
  // Options and files first, so that a bad one fails at once with one line, before the cases
  // are built (which may print notes) and before the long run.
  const std::vector<Implementation> impls = implementations(o);
  const nlohmann::json baseline = o.baseline.empty() ? nlohmann::json() : read_baseline(o.baseline);
  const std::optional<fs::path> data = data_dir(o);
  const std::vector<SuiteCase> cases = builtin_cases({data});
  const std::vector<const SuiteCase*> selected = select_cases(cases, o.quick, o.cases);
  if (o.list) {
    list_cases(selected);
    return;
  }
  const fs::path dir = o.output;
  std::error_code error;
  fs::create_directories(dir, error);
  if (error)
    throw std::runtime_error(dir.string() +
                             ": cannot create the output directory: " + error.message());

  const auto start = std::chrono::steady_clock::now();
  const std::vector<CaseResult> results = run_suite(selected, impls, terminal_progress());
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();

  SuiteRunInfo info{
      o.quick, o.cases, seconds, impls, data ? data->string() : "", o.impl_timeout, {}};
  nlohmann::json json = results_json(results, info);
  std::optional<BaselineComparison> comparison;
  if (!baseline.is_null()) {
    comparison = compare_with_baseline(baseline, json, o.baseline);
    json["baseline"] = comparison->to_json();
  }
  const fs::path results_file = dir / "results.json";
  io::write_text_atomic(results_file, json.dump(2) + "\n");
  if (!o.save_baseline.empty())
    io::write_text_atomic(o.save_baseline, baseline_json(json).dump(1) + "\n");
  std::cout << summary_table(results, seconds) << "results: " << results_file.string() << '\n';
  if (comparison) {
    for (const Regression& r : comparison->regressions)
      std::cout << "regression: " << comparison->regression_line(r) << '\n';
    std::cout << "baseline " << o.baseline << ": " << comparison->compared << " scores compared, "
              << comparison->regressions.size() << " regressions, " << comparison->notes.size()
              << " notes (results.json: baseline.notes)\n";
  }
  render_report(dir);

  // With a baseline, the exit status is about regressions: a case that already failed in the
  // baseline is a known failure, one that newly fails is a regression (docs/suite.md).
  if (comparison) {
    if (!comparison->regressions.empty())
      throw std::runtime_error(std::to_string(comparison->regressions.size()) +
                               " regressions against " + o.baseline + " (details in " +
                               results_file.string() + ": baseline.regressions)");
    return;
  }
  std::size_t failed = 0;
  for (const CaseResult& r : results) failed += r.passed ? 0 : 1;
  if (failed > 0)
    throw std::runtime_error(std::to_string(failed) + " of " + std::to_string(results.size()) +
                             " cases missed a threshold (details in " + results_file.string() +
                             ")");
}

}  // namespace

void add_suite_command(CLI::App& app) {
  CLI::App* cmd = app.add_subcommand("suite", "Run the validation battery (the main job)");
  auto o = std::make_shared<SuiteOptions>();
  cmd->add_option("-o,--output", o->output, "directory for results.json and index.html")
      ->capture_default_str();
  cmd->add_option("--impl",
                  o->impls,
                  "another implementation, NAME='CMD {dataset} {model} {order} {block_rows}' "
                  "(repeatable; docs/suite.md)");
  cmd->add_option("--impl-timeout", o->impl_timeout, "seconds per identification of an --impl")
      ->capture_default_str();
  cmd->add_option("--data",
                  o->data,
                  "real data folder (daisy/, mocap/); default ../shared/data beside the sources "
                  "when present");
  cmd->add_flag("--no-data", o->no_data, "skip the real-data cases");
  cmd->add_option("--baseline", o->baseline, "results.json to compare every score with");
  cmd->add_option("--save-baseline",
                  o->save_baseline,
                  "also write this run as a baseline (results.json without the per-run records)");
  cmd->add_flag("--quick", o->quick, "only the quick subset");
  cmd->add_option("--cases", o->cases, "run only the cases whose name matches this glob");
  cmd->add_flag("--list", o->list, "list the selected cases and exit");
  cmd->callback([o] { run_suite_command(*o); });
}

}  // namespace locoid::cli
