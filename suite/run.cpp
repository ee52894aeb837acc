#include "suite/run.hpp"

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <iostream>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "reference/io/atomic_file.hpp"
#include "suite/cases/battery.hpp"
#include "suite/data_folder.hpp"
#include "suite/implementations/builtin.hpp"
#include "suite/implementations/external.hpp"
#include "suite/report_renderer.hpp"
#include "suite/results/baseline.hpp"
#include "suite/results/results_json.hpp"
#include "suite/results/summary_table.hpp"
#include "suite/results/verdict_counts.hpp"
#include "suite/runner.hpp"

namespace locoid::suite {
namespace {

namespace fs = std::filesystem;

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
  return find_data_folder();
}

std::string join(const std::vector<std::string>& names) {
  std::string text;
  for (const std::string& name : names) text += (text.empty() ? "" : ", ") + name;
  return text;
}

void check_new_name(const std::vector<Implementation>& all, const std::string& name) {
  for (const Implementation& i : all)
    if (i.name == name) throw std::invalid_argument("--impl " + name + " is given twice");
}

std::vector<Implementation> implementations(const SuiteOptions& o, const fs::path& keep_failed) {
  std::vector<Implementation> all = {reference_implementation()};
  for (Implementation& i : slicot_implementations()) all.push_back(std::move(i));
  for (const std::string& text : o.impls) {
    const ImplementationSpec spec = parse_implementation_spec(text);
    check_new_name(all, spec.name);
    all.push_back(external_implementation(spec, o.impl_timeout, keep_failed));
  }
  for (const Implementation& i : o.in_process) {
    check_implementation_name(i.name);
    check_new_name(all, i.name);
    all.push_back(i);
  }
  return all;
}

/// --judge, or its default: the --impl implementations when there are any, else the reference.
std::vector<std::string> judged_names(const SuiteOptions& o,
                                      const std::vector<Implementation>& impls) {
  std::vector<std::string> names = o.judge;
  if (names.empty())
    for (std::size_t i = impls.size() - o.impls.size() - o.in_process.size(); i < impls.size(); ++i)
      names.push_back(impls[i].name);  // the --impl and in-process ones come after the built-ins
  if (names.empty()) names.push_back("reference");
  std::vector<std::string> known;
  for (const Implementation& i : impls) known.push_back(i.name);
  for (const std::string& name : names)
    if (std::none_of(
            impls.begin(), impls.end(), [&](const Implementation& i) { return i.name == name; }))
      throw std::invalid_argument("--judge: '" + name + "' is not an implementation of this run (" +
                                  join(known) + "; hint: an --impl NAME or a built-in)");
  return names;
}

/// The --keep-failed directory, created and made absolute (the rerun commands hold its paths).
fs::path keep_failed_dir(const std::string& dir) {
  if (dir.empty()) return {};
  std::error_code error;
  fs::create_directories(dir, error);
  if (error)
    throw std::runtime_error("--keep-failed " + dir +
                             ": cannot create the directory: " + error.message());
  return fs::absolute(dir);
}

/// Every case's CaseOutcome::files under `dir`, each written atomically. A name that would leave
/// `dir` is a bug of the case that made it.
void write_case_files(const fs::path& dir, const std::vector<CaseResult>& results) {
  for (const CaseResult& r : results)
    for (const ImplementationResult& i : r.implementations)
      for (const auto& [name, contents] : i.outcome.files) {
        const fs::path relative = fs::path(name).lexically_normal();
        if (relative.empty() || relative.is_absolute() || *relative.begin() == "..")
          throw std::logic_error(r.suite_case->name + ": file '" + name +
                                 "' is not inside the output folder");
        fs::create_directories((dir / relative).parent_path());
        io::write_text_atomic(dir / relative, contents);
      }
}

}  // namespace

SuiteRunResult run(const SuiteOptions& o) {
  if (!(o.impl_timeout > 0))
    throw std::invalid_argument("--impl-timeout: expected seconds > 0, got " +
                                std::to_string(o.impl_timeout));
  // Options and files first, so that a bad one fails at once with one line, before the cases
  // are built (which may print notes) and before the long run.
  const fs::path keep_failed = keep_failed_dir(o.keep_failed);
  const std::vector<Implementation> impls = implementations(o, keep_failed);
  const std::vector<std::string> judged = judged_names(o, impls);
  const nlohmann::json baseline = o.baseline.empty() ? nlohmann::json() : read_baseline(o.baseline);
  const std::optional<fs::path> data = data_dir(o);
  const Battery battery = builtin_battery(data);
  const std::vector<const SuiteCase*> selected = select_cases(battery.cases, o.quick, o.cases);
  // After the selection, so that a --cases matching nothing fails with its one line; not under
  // --no-data, which asked for the real-data cases to be left out.
  if (!o.no_data)
    for (const std::string& note : battery.notes) std::cerr << "locoid: note: " << note << '\n';
  if (o.list) {
    list_cases(selected);
    return {};
  }
  const fs::path dir = o.output;
  std::error_code error;
  fs::create_directories(dir, error);
  if (error)
    throw std::runtime_error(dir.string() +
                             ": cannot create the output directory: " + error.message());

  const auto start = std::chrono::steady_clock::now();
  const std::vector<CaseResult> results = run_suite(selected, impls, o.progress, judged);
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();

  SuiteRunInfo info{.quick = o.quick,
                    .cases_pattern = o.cases,
                    .seconds = seconds,
                    .implementations = impls,
                    .data_dir = data ? data->string() : "",
                    .impl_timeout_seconds = o.impl_timeout,
                    .judged = judged,
                    .keep_failed = keep_failed.string(),
                    .baseline = {}};
  nlohmann::json json = results_json(results, info);
  std::optional<BaselineComparison> comparison;
  if (!baseline.is_null()) {
    comparison = compare_with_baseline(baseline, json, o.baseline);
    json["baseline"] = comparison->to_json();
  }
  write_case_files(dir, results);
  const fs::path results_file = dir / "results.json";
  io::write_text_atomic(results_file, json.dump(2) + "\n");
  if (!o.save_baseline.empty())
    io::write_text_atomic(o.save_baseline, baseline_json(json).dump(1) + "\n");
  std::vector<std::string> names;
  for (const Implementation& i : impls) names.push_back(i.name);
  const std::vector<VerdictCounts> counts = count_verdicts(results, names, judged);
  std::cout << summary_table(results, seconds, counts);
  for (const CaseResult& r : results)
    for (const ImplementationResult& i : r.implementations)
      for (const RunRecord& run : i.outcome.runs)
        if (!run.rerun_command.empty())
          std::cout << "kept: " << i.implementation << ", "
                    << run_name(r.suite_case->name, run.label) << ": " << run.kept_dir
                    << "; rerun: " << run.rerun_command << '\n';
  std::cout << "results: " << results_file.string() << '\n';
  if (comparison) {
    for (const Regression& r : comparison->regressions)
      std::cout << "regression: " << comparison->regression_line(r) << '\n';
    std::cout << "baseline " << o.baseline << ": " << comparison->compared << " scores compared, "
              << comparison->regressions.size() << " regressions, " << comparison->notes.size()
              << " notes (results.json: baseline.notes)\n";
  }
  render_report(dir);

  std::size_t internal = 0;
  for (const CaseResult& r : results)
    for (const ImplementationResult& i : r.implementations)
      internal += i.end == RunEnd::kInternalError ? 1 : 0;
  if (internal > 0)
    return {SuiteVerdict::kInternalError,
            std::to_string(internal) + " runs ended in an internal error (details in " +
                results_file.string() + ")"};
  // A judged implementation that ran nothing was not judged at all: never a pass, with or without
  // a baseline (its cases are "not run", which no baseline can excuse).
  const std::vector<std::string> idle = judged_that_ran_nothing(counts);
  if (!idle.empty())
    return {SuiteVerdict::kFailed,
            "nothing was judged: " + join(idle) +
                " (hint: `locoid suite --list` marks the reference-only cases; select cases it "
                "runs, or --judge another implementation)"};
  // With a baseline, the exit status is about regressions: a case that already failed in the
  // baseline is a known failure, one that newly fails is a regression (docs/suite.md).
  if (comparison) {
    if (!comparison->regressions.empty())
      return {SuiteVerdict::kFailed,
              std::to_string(comparison->regressions.size()) + " regressions against " +
                  o.baseline + " (details in " + results_file.string() + ": baseline.regressions)"};
    return {};
  }
  std::size_t failed = 0;
  for (const CaseResult& r : results)
    failed += r.verdict == Verdict::kMissed || r.verdict == Verdict::kErrored ? 1 : 0;
  if (failed > 0)
    return {SuiteVerdict::kFailed,
            std::to_string(failed) + " of " + std::to_string(results.size()) +
                " cases failed for " + join(judged) + " (judged; details in " +
                results_file.string() + ")"};
  return {};
}

}  // namespace locoid::suite
