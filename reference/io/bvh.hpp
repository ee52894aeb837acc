/// @file
/// BVH motion capture files: reader and writer (../shared/DESIGN.md section 3: io/ is the only
/// place that knows file formats).
///
/// Supported: one ROOT, any channel order per joint (files mix them), 0 to 6 channels per joint,
/// End Site, "Frames:" and "Frame Time:". Channel values are kept as written (file units,
/// degrees); see reference/skeleton/skeleton.hpp for how forward kinematics reads them.
/// Bad input throws locoid::io::FileError naming the line; a lying header cannot cause a large
/// allocation (the frame count is checked against the bytes that follow before anything is
/// reserved).
#pragma once

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <iosfwd>
#include <string>
#include <string_view>

#include "reference/io/file_error.hpp"
#include "reference/skeleton/skeleton.hpp"

namespace locoid::io {

struct BvhFile {
  Skeleton skeleton;
  Motion motion;  ///< frames x skeleton.channel_count()
};

struct BvhReadOptions {
  /// Multiplies offsets, end sites and position channels (1 = keep the file's unit; the file
  /// does not state it: see locoid::estimate_units). Must be finite and > 0.
  double scale = 1.0;
  std::size_t max_frames = 10'000'000;  ///< more is refused as absurd
  int max_joints = 10'000;
  int max_depth = 256;                       ///< nesting of JOINT blocks
  std::uintmax_t max_file_bytes = 1u << 30;  ///< read_bvh refuses larger files
};

/// Reads a BVH file. Throws FileError (file, "line N", problem, hint) for: a file that cannot be
/// read or is too large; a hierarchy with no root or a second root; unknown keywords or channel
/// names; a channel count other than 0..6 or one that does not match the names that follow;
/// duplicate or empty joint names; too deep nesting or too many joints; a truncated file; a frame
/// line whose number of values differs from the CHANNELS total; non-numeric values, NaN, Inf or
/// out-of-range numbers; a frame count above max_frames or larger than the rest of the file can
/// hold; a frame time that is not a positive finite number; data after the last frame.
BvhFile read_bvh(const std::filesystem::path& path, const BvhReadOptions& options = {});

/// The same, from text in memory; `name` is used in error messages only.
BvhFile parse_bvh(std::string_view text,
                  const std::filesystem::path& name,
                  const BvhReadOptions& options = {});

struct BvhWriteOptions {
  /// Digits after the decimal point, or -1 (default) for the shortest text that reads back to
  /// exactly the same double (std::to_chars): then read -> write -> read is bit-exact.
  int precision = -1;
};

/// Writes skeleton and motion as BVH text (tab-indented). Throws std::invalid_argument if the
/// motion does not have skeleton.channel_count() columns, holds NaN/Inf, or the frame time is
/// not positive and finite.
void write_bvh(std::ostream& out,
               const Skeleton& skeleton,
               const Motion& motion,
               const BvhWriteOptions& options = {});

/// write_bvh into a string.
std::string to_bvh_string(const Skeleton& skeleton,
                          const Motion& motion,
                          const BvhWriteOptions& options = {});

/// Writes atomically (write_text_atomic: a synced temporary in the same folder, renamed),
/// so a reader never sees half a file. Throws FileError if the file cannot be written.
void write_bvh_file(const std::filesystem::path& path,
                    const Skeleton& skeleton,
                    const Motion& motion,
                    const BvhWriteOptions& options = {});

}  // namespace locoid::io
