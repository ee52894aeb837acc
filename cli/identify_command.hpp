/// @file
/// `locoid identify DATASET -o MODEL`: one reference identification, written as a model file
/// (DESIGN.md section 4) with the run's report as attributes on /model.
///
/// Outcome policy: when identify() reports a status other than success (the data are not
/// persistently exciting, or a least-squares step is ill-conditioned) the model is still written
/// (its `status` and `message` attributes say why) and one `locoid: warning: ...` line goes to
/// stderr; the exit code is 0. A model holding NaN or Inf is never written: that is an error
/// (exit code 1, no output file).
#pragma once

#include <CLI/CLI.hpp>

namespace locoid::cli {

/// Registers `identify` on `app`.
void add_identify_command(CLI::App& app);

}  // namespace locoid::cli
