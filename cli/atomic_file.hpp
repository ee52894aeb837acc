/// @file
/// Atomic writes of the command's text outputs (JSON, tables): a reader sees the old file or the
/// complete new one, never a partial file. HDF5 outputs are written atomically by locoid::io.
#pragma once

#include <filesystem>
#include <string_view>

namespace locoid::cli {

/// Writes `text` to a temporary file beside `file`, then renames it over `file`.
/// Throws std::runtime_error naming the file (and removes the temporary) if any step fails.
void write_text_atomic(const std::filesystem::path& file, std::string_view text);

}  // namespace locoid::cli
