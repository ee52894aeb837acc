/// @file
/// The one way locoid writes an output file (HDF5, BVH, JSON): a reader sees the old file or the
/// complete new one, never a partial file, and after a crash or power loss the new file is
/// either absent or whole.
#pragma once

#include <filesystem>
#include <functional>
#include <string_view>

namespace locoid::io {

/// Writes `file` atomically. `fill` writes the complete new content to the given temporary path
/// (in the same folder as `file`, so that the rename cannot cross file systems) and closes it.
/// Then: fsync of the temporary (its data is on disk before the name points at it), rename over
/// `file` (atomic on POSIX), fsync of the folder (the rename itself is durable). If `fill`
/// throws or any step fails, the temporary is removed, `file` is left as it was, and the error
/// propagates (FileError naming `file` for the steps done here).
void write_file_atomic(const std::filesystem::path& file,
                       const std::function<void(const std::filesystem::path& temporary)>& fill);

/// write_file_atomic with `text` as the content (JSON, BVH, tables).
void write_text_atomic(const std::filesystem::path& file, std::string_view text);

}  // namespace locoid::io
