/// @file
/// Validated HDF5 building blocks shared by the locoid file formats: open, read and write groups,
/// float64 arrays and scalar attributes, with every failure reported as an io::FileError that
/// names the file and the path inside it. Internal to locoid_io (hdf5_files.cpp and any later
/// HDF5 format, e.g. the locomotion model file); users include hdf5_files.hpp.
///
/// Order on disk is C order (row-major), as h5py and MATLAB users expect:
/// - "samples" (u, y: channels x N in memory) are the (N, channels) dataset, byte for byte;
/// - "matrices" (A, B, C, D: rows x cols in memory) are the (rows, cols) dataset (transposed
///   through a row-major copy, because Eigen is column-major);
/// - vectors are 1-D datasets.
/// Readers accept any HDF5 floating type (float32, big-endian, ...) and convert it to double;
/// integer, string or compound datasets are rejected. They do not check finiteness: the format
/// validators do that, naming the sample and channel.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "reference/io/hdf5_files.hpp"
#include "reference/io/hdf5_handle.hpp"

namespace locoid::io::detail {

/// An open HDF5 file (its root group) or group, with what every error message needs.
struct Hdf5Node {
  std::filesystem::path file;  ///< the file as the caller named it (never the temporary)
  std::string path;            ///< path inside the file, "/" for the root
  Hdf5Handle handle;

  /// path + "/" + name, without doubling the root's slash.
  std::string child_path(const std::string& name) const;
  /// `attribute "name" of /path`, the `where` of an attribute's errors.
  std::string attribute_where(const std::string& name) const;
};

/// Throws FileError(node.file, where, problem, hint).
[[noreturn]] void fail(const Hdf5Node& node,
                       const std::string& where,
                       const std::string& problem,
                       const std::string& hint = {});

/// The innermost message on HDF5's error stack, as " (HDF5: ...)", or "" when there is none.
std::string hdf5_message();

/// "000", "001", ..., "999", "1000": the member name of the index-th experiment or x0.
std::string index_name(std::size_t index);

/// "(5, 2)" or "(5,)": a shape as numpy prints it.
std::string shape_text(const std::vector<hsize_t>& dims);

// --- reading -------------------------------------------------------------------------------

/// Opens an existing HDF5 file read-only. Throws FileError if it is missing, a directory, not an
/// HDF5 file (`what` names the expected kind, e.g. "a locoid dataset file") or unreadable.
Hdf5Node open_file_for_reading(const std::filesystem::path& file, const std::string& what);

/// Checks the root attributes `format` (a string equal to `format`) and `version` (an integer
/// equal to `version`). Throws FileError naming the attribute otherwise.
void check_format(const Hdf5Node& root, const std::string& format, std::int64_t version);

/// True if `parent` has a link called `name` (of any kind).
bool has_member(const Hdf5Node& parent, const std::string& name);

/// Opens the group parent/name. Throws FileError if it is missing (with `hint`) or not a group.
Hdf5Node open_group(const Hdf5Node& parent, const std::string& name, const std::string& hint = {});
/// As open_group, but returns nullopt when there is no such member.
std::optional<Hdf5Node> open_optional_group(const Hdf5Node& parent, const std::string& name);

/// The members of `group` named by decimal indices ("000", "001", or "0", "1", ...), sorted
/// numerically. Throws FileError unless every name is a decimal index and the indices are
/// exactly 0, 1, ..., K-1 (no gaps, no duplicates such as "1" and "001"). `what` names one
/// member in messages ("experiment").
std::vector<std::string> indexed_members(const Hdf5Node& group, const std::string& what);

/// Reads the 2-D dataset parent/name of shape (N, channels) into a channels x N matrix.
/// `shape_name` describes the expected shape in messages, e.g. "(N, m)".
Eigen::MatrixXd read_samples(const Hdf5Node& parent,
                             const std::string& name,
                             const std::string& shape_name);
/// An open (N, channels) float dataset, for reading or writing a range of rows at a time.
struct SampleArray {
  Hdf5Handle dataset;
  Eigen::Index samples = 0, channels = 0;  ///< N and the channels
};
/// Opens the 2-D float dataset parent/name of shape (N, channels) without reading it.
SampleArray open_samples(const Hdf5Node& parent,
                         const std::string& name,
                         const std::string& shape_name);
/// Rows first .. first + out.cols() - 1 of `array` (parent/name) into the channels x count
/// matrix out (sized by the caller), by one hyperslab read: works on contiguous and chunked (and
/// compressed) layouts.
void read_sample_rows(const Hdf5Node& parent,
                      const std::string& name,
                      const SampleArray& array,
                      Eigen::Index first,
                      Eigen::MatrixXd& out);

/// Reads the 2-D dataset parent/name of shape (rows, cols) into a rows x cols matrix.
Eigen::MatrixXd read_matrix(const Hdf5Node& parent,
                            const std::string& name,
                            const std::string& shape_name);
/// Reads the 1-D dataset parent/name.
Eigen::VectorXd read_vector(const Hdf5Node& parent,
                            const std::string& name,
                            const std::string& shape_name);

/// Reads the scalar attribute `name` of `node`: integers (signed, or unsigned up to INT64_MAX)
/// as int64, floats as double, fixed- or variable-length strings (ASCII or UTF-8) as std::string.
/// A numpy bool (h5py's enum FALSE = 0, TRUE = 1) reads as the integer 0 or 1, so it is accepted
/// where a flag is expected. Returns nullopt if there is no such attribute; throws FileError for
/// arrays and other types (a known attribute keeps its type check).
std::optional<AttributeValue> read_attribute(const Hdf5Node& node, const std::string& name);
/// Every attribute of `node` that read_attribute can represent. The others (arrays, complex or
/// compound values, enums other than bool, unsigned integers above INT64_MAX) are ignored: the
/// file contract says unknown members are ignored, and other writers put any type there.
Attributes read_attributes(const Hdf5Node& node);
/// A required string attribute.
std::string read_string_attribute(const Hdf5Node& node,
                                  const std::string& name,
                                  const std::string& hint);
/// An optional number attribute (integer or float, returned as double).
std::optional<double> read_number_attribute(const Hdf5Node& node, const std::string& name);

// --- writing -------------------------------------------------------------------------------

/// Writes `file` atomically: `body` fills the root of a new temporary file
/// `<file>.tmp-<pid>-<counter>` in the same directory, which is closed, synced to disk and then
/// renamed over `file`. If anything fails (body throws, the directory does not exist, the disk is
/// full, the rename fails) the temporary is removed, `file` is left as it was, and FileError (or
/// body's exception) propagates.
void write_atomically(const std::filesystem::path& file,
                      const std::function<void(const Hdf5Node& root)>& body);

/// Creates the group parent/name.
Hdf5Node create_group(const Hdf5Node& parent, const std::string& name);

/// Writes a channels x N matrix as the float64 dataset (N, channels) parent/name.
void write_samples(const Hdf5Node& parent, const std::string& name, const Eigen::MatrixXd& samples);
/// Creates the float64 dataset parent/name of shape (samples, channels), HDF5-chunked by
/// chunk_rows rows (clamped to [1, samples]) and gzip-compressed at gzip_level (1-9; 0: not
/// compressed), to be filled by write_sample_rows.
SampleArray create_samples(const Hdf5Node& parent,
                           const std::string& name,
                           Eigen::Index samples,
                           Eigen::Index channels,
                           Eigen::Index chunk_rows,
                           int gzip_level);
/// Writes the channels x count matrix rows as rows first .. first + count - 1 of `array`.
void write_sample_rows(const Hdf5Node& parent,
                       const std::string& name,
                       const SampleArray& array,
                       Eigen::Index first,
                       const Eigen::MatrixXd& rows);
/// Writes a rows x cols matrix as the float64 dataset (rows, cols) parent/name, C order.
void write_matrix(const Hdf5Node& parent, const std::string& name, const Eigen::MatrixXd& matrix);
/// Writes a vector as the 1-D float64 dataset parent/name.
void write_vector(const Hdf5Node& parent, const std::string& name, const Eigen::VectorXd& vector);

/// Writes a scalar attribute: int64 as a little-endian int64, double as float64, strings as
/// variable-length UTF-8 (what h5py writes for a Python str, and reads back as str).
void write_attribute(const Hdf5Node& node, const std::string& name, const AttributeValue& value);
void write_attributes(const Hdf5Node& node, const Attributes& attributes);

}  // namespace locoid::io::detail
