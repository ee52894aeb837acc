/// @file
/// A model given by an implementation outside locoid's own code (a command's model file, a Python
/// function's result), checked against the data it was made from and turned into the suite's
/// Identification with the implementation's own status and message.
#pragma once

#include <Eigen/Core>
#include <span>
#include <string>

#include "reference/io/hdf5_files.hpp"
#include "suite/case.hpp"

namespace locoid::suite {

/// Checks B, C, D against the data's m and p and A's order n, n against `order` when one was
/// asked for (> 0), and the x0 count (none, or one per experiment); throws std::runtime_error
/// "<who>: <what> (hint: ...)" otherwise. The result holds the model, x0, singular values and
/// operating point, order n and block_rows; `status` and `message` are the /model attributes of
/// that name verbatim (status_source "model_file"), or "success" (source "none") without one;
/// `singular_values_of` and `method` likewise (kPoMoespSingularValues and "" without them), and
/// the stage times from the `seconds_<stage>` attributes present (io::read_stage_seconds; a
/// malformed one throws). The run's own time (`seconds`) is left to the caller.
Identification foreign_identification(const io::ModelFile& file,
                                      std::span<const Experiment> experiments,
                                      Eigen::Index order,
                                      Eigen::Index block_rows,
                                      const std::string& who);

}  // namespace locoid::suite
