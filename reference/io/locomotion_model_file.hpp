/// @file
/// The HDF5 locomotion-model file (../shared/DESIGN.md section 4; docs/file_formats.md): the
/// skeleton, the frame time, units, the seven sub-models (each a model group like a model file's
/// /model) with their operating points, and the training signals the evaluation baselines need.
#pragma once

#include <filesystem>

#include "reference/io/file_error.hpp"
#include "reference/locomotion/locomotion_model.hpp"

namespace locoid::io {

/// Writes atomically (a temporary beside `file`, renamed on success). The model is checked
/// first (validate_locomotion_model); nothing is created if that fails (FileError).
void write_locomotion_model(const std::filesystem::path& file, const LocomotionModel& model);

/// Reads and validates the whole file. Throws FileError naming the file, the path inside it,
/// what was expected and what was found: not HDF5, another format or version, a missing group
/// or attribute, an array of the wrong shape, a skeleton that does not build (bad parent,
/// unknown channel), chains that disagree with the sub-models, non-finite values.
LocomotionModel read_locomotion_model(const std::filesystem::path& file);

}  // namespace locoid::io
