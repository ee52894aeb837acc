/// @file
/// `locoid suite [--impl NAME=CMD]... [--data DIR | --no-data] [--baseline FILE] [--cases GLOB]
/// [--quick] [--impl-timeout S] [--list] -o OUT`: the main job (docs/suite.md), run by
/// app::run_suite (app/suite.hpp). Exit code 1 when a case misses a threshold or a score regresses
/// against the baseline, 3 when a run hit an internal error.
#pragma once

#include <CLI/CLI.hpp>

namespace locoid::cli {

/// Registers `suite` on `app`.
void add_suite_command(CLI::App& app);

}  // namespace locoid::cli
