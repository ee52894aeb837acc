/// @file
/// An implementation given as a function in this process (the Python package's callables,
/// docs/python.md): no files, no interpreter start-up. The suite times the call and scores the
/// model it returns exactly like a command's model file.
#pragma once

#include <Eigen/Core>
#include <functional>
#include <span>
#include <string>

#include "reference/io/hdf5_files.hpp"
#include "suite/case.hpp"

namespace locoid::suite {

/// Gets the experiments, the order asked for (0: its own choice) and the block rows s (always
/// > 0: the reference's default when the case leaves it open); returns the model as a model file
/// would hold it (x0 may be empty; the /model attributes `status` and `message` are its own).
/// Throws when it gives no model.
using ModelFunction = std::function<io::ModelFile(
    std::span<const Experiment> experiments, Eigen::Index order, Eigen::Index block_rows)>;

/// The implementation `name` calling `function` once per identification. The model is checked
/// like a command's (foreign_model.hpp). The run's time is the call's wall time; a call that
/// returns or throws after `timeout_seconds` fails with a RunError marked timed out naming the
/// limit (a function cannot be killed: the caller interrupts it, e.g. Python's SIGALRM, or the
/// run is failed when it returns). Any other exception fails the run with its message, prefixed
/// with `name`.
Implementation in_process_implementation(const std::string& name,
                                         ModelFunction function,
                                         double timeout_seconds);

}  // namespace locoid::suite
