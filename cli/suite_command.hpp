/// @file
/// `locoid suite [-o DIR] [--quick] [--cases GLOB] [--list]`: the main job. Runs the built-in
/// battery (suite_cases.hpp) on the reference implementation, writes DIR/results.json
/// (results_json.hpp), prints a summary table on stdout and fails (exit code 1) if any case
/// misses a threshold. Progress goes to stderr when it is a terminal.
#pragma once

#include <CLI/CLI.hpp>

namespace locoid::cli {

/// Registers `suite` on `app`.
void add_suite_command(CLI::App& app);

}  // namespace locoid::cli
