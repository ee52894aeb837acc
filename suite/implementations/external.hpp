/// @file
/// An implementation given as a command template (DESIGN.md section 4, docs/suite.md):
/// `--impl NAME='python3 mine.py {dataset} {model} {order} {block_rows}'`. For each
/// identification the suite writes the experiments to a temporary locoid dataset file (no
/// /truth), runs the command under a time limit, and reads and validates the model file it wrote.
#pragma once

#include <filesystem>
#include <string>

#include "suite/case.hpp"

namespace locoid::suite {

/// The command of one identification: {dataset} and {model} become the shell-quoted paths,
/// {order} the order asked for (0: the implementation chooses), {block_rows} the block rows s
/// (always > 0: the reference's default when the case leaves it open). Other text, braces
/// included, is kept as written.
std::string expand_command(const std::string& command_template,
                           const std::string& dataset,
                           const std::string& model,
                           long order,
                           long block_rows);

/// Throws std::invalid_argument("--impl: name '...' may hold only ...<form>") unless `name` holds
/// only letters, digits, '_', '-' and '.' and is not a built-in's (any implementation's name).
void check_implementation_name(const std::string& name, const std::string& form = {});

/// Parses NAME=TEMPLATE. NAME: letters, digits, '_', '-' or '.', not "reference" or "slicot";
/// the template must contain {dataset} and {model}. Throws std::invalid_argument saying what is
/// wrong and showing the expected form.
struct ImplementationSpec {
  std::string name, command;
};
ImplementationSpec parse_implementation_spec(const std::string& text);

/// The external implementation. `identify` throws a RunError (case.hpp), naming the
/// implementation and the command, when the command fails (non-zero exit, signal, timeout: then
/// also the limit) or its model file is missing, unreadable or does not fit the data (shapes,
/// order, x0 count). A model it accepts keeps the file's own /model attributes `status` and
/// `message` and its `seconds`, beside the command's wall time (Identification). Each run gets
/// its own directory (dataset.h5, model.h5, log): under the system's temp dir, removed after
/// the run; or, when `keep_failed` is not empty, under that (existing) directory, where the
/// directory of a failed run stays and the RunError carries it and the command that reruns it.
/// take_stderr returns the commands' stdout and stderr since the last call.
Implementation external_implementation(const ImplementationSpec& spec,
                                       double timeout_seconds,
                                       const std::filesystem::path& keep_failed = {});

}  // namespace locoid::suite
