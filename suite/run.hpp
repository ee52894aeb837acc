/// @file
/// `locoid suite [--impl NAME=CMD]... [--data DIR | --no-data] [--baseline FILE] [--cases GLOB]
/// [--quick] [--impl-timeout S] [--list] -o OUT`: the main job (docs/suite.md). Runs the
/// built-in battery (suite_cases.hpp) on `reference`, `slicot` and every --impl, writes
/// OUT/results.json (docs/results_schema.md), prints a summary table, compares with the
/// baseline, renders OUT/index.html (reports/render_report.py) and prints how to open it.
/// Exit code 1 when a case misses a threshold or a score regresses against the baseline.
/// Progress goes to stderr when it is a terminal.
#pragma once

#include <CLI/CLI.hpp>

namespace locoid::cli {

/// Registers `suite` on `app`.
void add_suite_command(CLI::App& app);

}  // namespace locoid::cli
