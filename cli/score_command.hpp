/// @file
/// `locoid score DATASET MODEL`: similarity-invariant scores of a model file against a dataset
/// file, printed as one JSON object on stdout (DESIGN.md section 6).
///
/// Truth-based scores are null when the dataset has no /truth. Simulation fit uses the model
/// file's own x0 (one per experiment): when the model file holds none the fit keys are null; when
/// it holds a different number than the dataset has experiments, that is an error.
#pragma once

#include <CLI/CLI.hpp>

namespace locoid::cli {

/// Registers `score` on `app`.
void add_score_command(CLI::App& app);

}  // namespace locoid::cli
