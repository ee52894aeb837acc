/// @file
/// Readers for the DaISy benchmark tables and for the octave diary files that hold SLICOT's
/// published results (../shared/data/daisy, ../shared/data/PROVENANCE.md).
#pragma once

#include <Eigen/Core>
#include <filesystem>
#include <string>

namespace locoid::io {

/// A whitespace-separated numeric table, one sample per line: returns rows x columns.
/// Throws FileError (with the line number) for a missing file, a non-numeric or non-finite
/// entry, a row of another width, or an empty table.
Eigen::MatrixXd read_numeric_table(const std::filesystem::path& file);

/// The matrix printed as `name =` in an octave diary (MATLAB-style "Columns i through j" blocks
/// are joined). Throws FileError if the name is absent or the block is malformed.
Eigen::MatrixXd read_diary_matrix(const std::filesystem::path& file, const std::string& name);

}  // namespace locoid::io
