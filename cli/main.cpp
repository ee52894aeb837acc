/// @file
/// The `locoid` command (DESIGN.md section 5). Each subcommand lives in its own file and registers
/// itself on the app; this file only turns every failure into one line on stderr and an exit code
/// (README, "Exit codes"): usage errors found by CLI11 exit with 2; a bug in locoid (a
/// std::logic_error other than std::invalid_argument, suite::is_internal_error) with 3, as
/// "internal error: ... (please report)"; every other error (bad values, bad files, failed
/// checks) with 1.

#include <CLI/CLI.hpp>
#include <exception>
#include <iostream>
#include <string>

#include "cli/bvh_command.hpp"
#include "cli/eval_command.hpp"
#include "cli/identify_command.hpp"
#include "cli/learn_command.hpp"
#include "cli/score_command.hpp"
#include "cli/suite_command.hpp"
#include "cli/synth_command.hpp"
#include "cli/view_command.hpp"
#include "cli/walk_command.hpp"
#include "reference/ident/blas_threads.hpp"
#include "suite/runner.hpp"

namespace {

/// Messages are printed as one line: embedded newlines become spaces.
std::string one_line(std::string text) {
  for (char& c : text)
    if (c == '\n' || c == '\r') c = ' ';
  while (!text.empty() && text.back() == ' ') text.pop_back();
  return text;
}

}  // namespace

int main(int argc, char** argv) {
  locoid::use_one_blas_thread_unless_chosen();  // why: reference/ident/blas_threads.hpp
  CLI::App app{"locoid: multi-dataset PO-MOESP identification and its validation suite", "locoid"};
  app.require_subcommand(1);
  locoid::cli::add_suite_command(app);
  locoid::cli::add_synth_command(app);
  locoid::cli::add_identify_command(app);
  locoid::cli::add_score_command(app);
  locoid::cli::add_bvh_command(app);
  locoid::cli::add_learn_command(app);
  locoid::cli::add_walk_command(app);
  locoid::cli::add_eval_command(app);
  locoid::cli::add_view_command(app);
  try {
    app.parse(argc, argv);
  } catch (const CLI::Success& e) {  // --help
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    std::cerr << "locoid: error: " << one_line(e.what()) << " (run 'locoid --help')\n";
    return 2;
  } catch (const std::exception& e) {
    if (locoid::suite::is_internal_error(e)) {
      std::cerr << "locoid: internal error: " << one_line(e.what()) << " (please report)\n";
      return 3;
    }
    std::cerr << "locoid: error: " << one_line(e.what()) << '\n';
    return 1;
  } catch (...) {
    std::cerr << "locoid: error: unexpected failure\n";
    return 1;
  }
  return 0;
}
