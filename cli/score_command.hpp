/// @file
/// `locoid score DATASET MODEL`: similarity-invariant scores of a model file against a dataset
/// file (app/score.hpp), printed as one JSON object on stdout (DESIGN.md section 6).
#pragma once

#include <CLI/CLI.hpp>

namespace locoid::cli {

/// Registers `score` on `app`.
void add_score_command(CLI::App& app);

}  // namespace locoid::cli
