#include "cli/suite_command.hpp"

#include <memory>
#include <stdexcept>

#include "app/suite.hpp"
#include "cli/progress.hpp"

namespace locoid::cli {
namespace {

// main.cpp turns these into the exit code: runtime_error 1, logic_error 3.
void run_suite_command(suite::SuiteOptions options) {
  app::SuiteResult result;
  {
    TerminalProgress progress("locoid suite");  // on a terminal: cases done, what runs now
    options.progress = [&progress](
                           std::size_t done, std::size_t total, const std::string& running) {
      progress.update(static_cast<double>(done), static_cast<double>(total), "cases", {}, running);
    };
    result = app::run_suite({options});
  }
  switch (result.verdict) {
    case suite::SuiteVerdict::kPassed:
      return;
    case suite::SuiteVerdict::kFailed:
      throw std::runtime_error(result.message);
    case suite::SuiteVerdict::kInternalError:
      throw std::logic_error(result.message);
  }
}

}  // namespace

void add_suite_command(CLI::App& app) {
  CLI::App* cmd = app.add_subcommand("suite", "Run the validation battery (the main job)");
  auto o = std::make_shared<suite::SuiteOptions>();
  cmd->add_option("-o,--output", o->output, "directory for results.json and index.html")
      ->capture_default_str();
  cmd->add_option("--impl",
                  o->impls,
                  "another implementation, NAME='CMD {dataset} {model} {order} {block_rows}' "
                  "(repeatable; docs/suite.md)");
  cmd->add_option("--impl-timeout", o->impl_timeout, "seconds per identification of an --impl")
      ->capture_default_str();
  cmd->add_option("--judge",
                  o->judge,
                  "the implementations whose results set the exit status, comma list (default: "
                  "the --impl ones, else reference); the others are comparisons")
      ->delimiter(',');
  cmd->add_option("--keep-failed",
                  o->keep_failed,
                  "keep the dataset, model and log of every failed --impl run in this directory, "
                  "with a command that reruns it");
  cmd->add_option("--data",
                  o->data,
                  "real data folder (daisy/, mocap/); default $LOCOID_DATA, else ../shared/data "
                  "beside the sources, else ~/.local/share/locoid/data (docs/data.md)");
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
