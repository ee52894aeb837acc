#include "cli/suite_command.hpp"

#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>
#include <stdexcept>
#include <string>

#include "cli/atomic_file.hpp"
#include "cli/results_json.hpp"
#include "cli/suite_cases.hpp"
#include "cli/suite_runner.hpp"
#include "cli/summary_table.hpp"

namespace locoid::cli {
namespace {

struct SuiteOptions {
  std::string output = "reports/out";
  std::string cases;
  bool quick = false;
  bool list = false;
};

void list_cases(const std::vector<const SuiteCase*>& cases) {
  for (const SuiteCase* c : cases)
    std::cout << c->name << (c->quick ? "  [quick]" : "") << "  " << c->description << '\n';
}

void run_suite_command(const SuiteOptions& o) {
  const std::vector<SuiteCase> cases = builtin_cases();
  const std::vector<const SuiteCase*> selected = select_cases(cases, o.quick, o.cases);
  if (o.list) {
    list_cases(selected);
    return;
  }
  const std::filesystem::path dir = o.output;
  std::error_code error;
  std::filesystem::create_directories(dir, error);
  if (error)
    throw std::runtime_error(dir.string() +
                             ": cannot create the output directory: " + error.message());

  const bool show_progress = ::isatty(STDERR_FILENO) == 1;
  const SuiteProgress progress =
      [show_progress](std::size_t i, std::size_t n, const SuiteCase& c, double elapsed) {
        if (show_progress)
          std::fprintf(stderr, "case %zu/%zu %s %.1f s\n", i, n, c.name.c_str(), elapsed);
      };
  const Implementation implementations[] = {reference_implementation()};
  const auto start = std::chrono::steady_clock::now();
  const std::vector<CaseResult> results = run_suite(selected, implementations, progress);
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();

  const std::filesystem::path results_file = dir / "results.json";
  write_text_atomic(results_file,
                    results_json(results, {o.quick, o.cases, seconds}).dump(2) + "\n");
  std::cout << summary_table(results, seconds) << "results: " << results_file.string() << '\n';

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
  cmd->add_option("-o,--output", o->output, "directory for results.json")->capture_default_str();
  cmd->add_flag("--quick", o->quick, "only the quick subset");
  cmd->add_option("--cases", o->cases, "run only the cases whose name matches this glob");
  cmd->add_flag("--list", o->list, "list the selected cases and exit");
  cmd->callback([o] { run_suite_command(*o); });
}

}  // namespace locoid::cli
