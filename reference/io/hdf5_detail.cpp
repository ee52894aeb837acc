#include "reference/io/hdf5_detail.hpp"

#include <algorithm>
#include <cctype>
#include <limits>
#include <stdexcept>
#include <system_error>

#include "reference/io/atomic_file.hpp"
#include "reference/io/file_error.hpp"

namespace locoid::io::detail {
namespace {

namespace fs = std::filesystem;
using RowMajorMatrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

// No dataset locoid reads is anywhere near this; it guards the size arithmetic against a
// corrupt or hostile header claiming (2^60, 2^60).
constexpr hsize_t kMaxElements = hsize_t{1} << 36;

std::string class_text(H5T_class_t type_class) {
  switch (type_class) {
    case H5T_INTEGER:
      return "integers";
    case H5T_FLOAT:
      return "floating-point values";
    case H5T_STRING:
      return "strings";
    case H5T_ENUM:
      return "an enum (h5py stores numpy bool as an enum)";
    case H5T_COMPOUND:
      return "a compound type";
    case H5T_ARRAY:
      return "an array type";
    case H5T_VLEN:
      return "variable-length sequences";
    case H5T_OPAQUE:
      return "opaque bytes";
    case H5T_REFERENCE:
      return "object references";
    case H5T_BITFIELD:
      return "a bitfield";
    default:
      return "an unknown HDF5 type";
  }
}

std::string kind_text(H5I_type_t type) {
  switch (type) {
    case H5I_GROUP:
      return "a group";
    case H5I_DATASET:
      return "a dataset";
    case H5I_DATATYPE:
      return "a named datatype";
    default:
      return "an HDF5 object of another kind";
  }
}

Hdf5Handle creation_plist(hid_t plist_class) {
  Hdf5Handle plist = plist_handle(H5Pcreate(plist_class));
  // No modification times in object headers: the same content gives the same bytes.
  if (plist) H5Pset_obj_track_times(plist.get(), false);
  return plist;
}

Hdf5Handle open_object(const Hdf5Node& parent,
                       const std::string& name,
                       H5I_type_t expected,
                       const std::string& hint) {
  const std::string where = parent.child_path(name);
  if (!has_member(parent, name)) fail(parent, where, "missing " + kind_text(expected), hint);
  Hdf5Handle object = object_handle(H5Oopen(parent.handle.get(), name.c_str(), H5P_DEFAULT));
  if (!object)
    fail(parent,
         where,
         "could not open it" + hdf5_message(),
         "a soft or external link may point to nothing");
  const H5I_type_t found = H5Iget_type(object.get());
  if (found != expected)
    fail(parent, where, "expected " + kind_text(expected) + ", found " + kind_text(found), hint);
  return object;
}

// Opens parent/name as a floating-point dataset of the given rank; returns its dims.
std::vector<hsize_t> open_float_dataset(const Hdf5Node& parent,
                                        const std::string& name,
                                        int rank,
                                        const std::string& shape_name,
                                        Hdf5Handle& dataset) {
  const std::string where = parent.child_path(name);
  dataset = open_object(parent, name, H5I_DATASET, "expected the " + shape_name + " array " + name);
  const Hdf5Handle type = datatype_handle(H5Dget_type(dataset.get()));
  if (!type) fail(parent, where, "could not read the datatype" + hdf5_message());
  const H5T_class_t type_class = H5Tget_class(type.get());
  if (type_class != H5T_FLOAT)
    fail(parent,
         where,
         "expected floating-point values (float64; float32 is converted), found " +
             class_text(type_class),
         "convert before writing, e.g. np.asarray(x, dtype=np.float64)");
  const Hdf5Handle space = dataspace_handle(H5Dget_space(dataset.get()));
  if (!space) fail(parent, where, "could not read the dataspace" + hdf5_message());
  if (H5Sget_simple_extent_type(space.get()) == H5S_NULL)
    fail(
        parent, where, "expected a " + std::to_string(rank) + "-D array, found an empty dataspace");
  const int found_rank = H5Sget_simple_extent_ndims(space.get());
  if (found_rank < 0) fail(parent, where, "could not read the shape" + hdf5_message());
  std::vector<hsize_t> dims(static_cast<std::size_t>(found_rank));
  if (found_rank > 0 && H5Sget_simple_extent_dims(space.get(), dims.data(), nullptr) < 0)
    fail(parent, where, "could not read the shape" + hdf5_message());
  if (found_rank != rank)
    fail(parent,
         where,
         "expected a " + std::to_string(rank) + "-D array " + shape_name + ", found a " +
             std::to_string(found_rank) + "-D array of shape " + shape_text(dims),
         rank == 1 ? "vectors are 1-D, e.g. np.zeros(n)"
                   : "matrices are 2-D; a single channel is still (N, 1), no channel is (N, 0)");
  hsize_t elements = 1;
  for (const hsize_t d : dims) {
    if (d > kMaxElements || (d > 0 && elements > kMaxElements / d))
      fail(parent, where, "shape " + shape_text(dims) + " is implausibly large");
    elements *= d;
  }
  return dims;
}

void read_doubles(const Hdf5Node& parent,
                  const std::string& name,
                  const Hdf5Handle& dataset,
                  double* out,
                  Eigen::Index count) {
  if (count == 0) return;  // nothing stored; HDF5 needs no buffer
  if (H5Dread(dataset.get(), H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, out) < 0)
    fail(parent,
         parent.child_path(name),
         "could not read the values" + hdf5_message(),
         "the dataset may use a filter this HDF5 library lacks (h5py's lzf): use gzip or none");
}

Eigen::Index to_index(hsize_t d) { return static_cast<Eigen::Index>(d); }

void write_doubles(const Hdf5Node& parent,
                   const std::string& name,
                   int rank,
                   const hsize_t* dims,
                   const double* data,
                   Eigen::Index count) {
  const std::string where = parent.child_path(name);
  const Hdf5Handle space = dataspace_handle(H5Screate_simple(rank, dims, nullptr));
  const Hdf5Handle dcpl = creation_plist(H5P_DATASET_CREATE);
  if (!space || !dcpl) fail(parent, where, "could not prepare the dataset" + hdf5_message());
  const Hdf5Handle dataset = dataset_handle(H5Dcreate2(parent.handle.get(),
                                                       name.c_str(),
                                                       H5T_IEEE_F64LE,
                                                       space.get(),
                                                       H5P_DEFAULT,
                                                       dcpl.get(),
                                                       H5P_DEFAULT));
  if (!dataset) fail(parent, where, "could not create the dataset" + hdf5_message());
  if (count > 0 &&
      H5Dwrite(dataset.get(), H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, data) < 0)
    fail(parent, where, "could not write the values" + hdf5_message(), "is the disk full?");
}

std::string read_string(const Hdf5Node& node,
                        const std::string& where,
                        const Hdf5Handle& attribute,
                        const Hdf5Handle& type) {
  const htri_t variable = H5Tis_variable_str(type.get());
  if (variable < 0) fail(node, where, "could not read the string type" + hdf5_message());
  if (variable > 0) {
    const Hdf5Handle memory = datatype_handle(H5Tcopy(H5T_C_S1));
    const H5T_cset_t cset = H5Tget_cset(type.get());
    if (!memory || H5Tset_size(memory.get(), H5T_VARIABLE) < 0 ||
        H5Tset_cset(memory.get(), cset == H5T_CSET_ERROR ? H5T_CSET_ASCII : cset) < 0)
      fail(node, where, "could not prepare a string type" + hdf5_message());
    char* text = nullptr;
    if (H5Aread(attribute.get(), memory.get(), &text) < 0)
      fail(node, where, "could not read the string" + hdf5_message());
    std::string value = text != nullptr ? text : "";
    H5free_memory(text);
    return value;
  }
  const std::size_t size = H5Tget_size(type.get());
  if (size == 0) fail(node, where, "could not read the string size" + hdf5_message());
  std::string value(size, '\0');
  if (H5Aread(attribute.get(), type.get(), value.data()) < 0)
    fail(node, where, "could not read the string" + hdf5_message());
  if (H5Tget_strpad(type.get()) == H5T_STR_SPACEPAD) {
    value.erase(value.find_last_not_of(' ') + 1);
  } else {
    value.resize(std::min(value.find('\0'), value.size()));
  }
  return value;
}

// Whether an attribute of a type locoid does not use is an error (a known attribute, whose type
// is checked) or is skipped (a member the contract does not know: other writers put arrays,
// complex numbers and compound values there).
enum class Foreign { kFail, kSkip };

// h5py writes numpy bool as an enum of int8 with the members FALSE = 0 and TRUE = 1.
std::optional<std::int64_t> bool_enum_value(const Hdf5Node& node,
                                            const std::string& where,
                                            const Hdf5Handle& attribute,
                                            const Hdf5Handle& type) {
  if (H5Tget_nmembers(type.get()) != 2) return std::nullopt;
  const Hdf5Handle native = datatype_handle(H5Tget_native_type(type.get(), H5T_DIR_ASCEND));
  if (!native) fail(node, where, "could not read the enum type" + hdf5_message());
  std::vector<unsigned char> raw(H5Tget_size(native.get()));
  if (raw.empty() || H5Aread(attribute.get(), native.get(), raw.data()) < 0)
    fail(node, where, "could not read the enum" + hdf5_message());
  char name[8] = {};
  if (H5Tenum_nameof(native.get(), raw.data(), name, sizeof name) < 0) return std::nullopt;
  if (std::string(name) == "TRUE") return 1;
  if (std::string(name) == "FALSE") return 0;
  return std::nullopt;
}

std::optional<AttributeValue> read_attribute_value(const Hdf5Node& node,
                                                   const std::string& where,
                                                   const Hdf5Handle& attribute,
                                                   Foreign foreign) {
  const Hdf5Handle type = datatype_handle(H5Aget_type(attribute.get()));
  const Hdf5Handle space = dataspace_handle(H5Aget_space(attribute.get()));
  if (!type || !space) fail(node, where, "could not read its type" + hdf5_message());
  const H5T_class_t type_class = H5Tget_class(type.get());
  if (H5Sget_simple_extent_type(space.get()) != H5S_SCALAR) {
    if (foreign == Foreign::kSkip) return std::nullopt;
    const hssize_t count = H5Sget_simple_extent_npoints(space.get());
    fail(node,
         where,
         "expected a scalar (one integer, float or string), found an array of " +
             std::to_string(count) + " " + class_text(type_class),
         "locoid attributes are single values, e.g. attrs['seed'] = 7");
  }
  switch (type_class) {
    case H5T_INTEGER: {
      if (H5Tget_sign(type.get()) == H5T_SGN_NONE && H5Tget_size(type.get()) >= 8) {
        std::uint64_t value = 0;
        if (H5Aread(attribute.get(), H5T_NATIVE_UINT64, &value) < 0)
          fail(node, where, "could not read the integer" + hdf5_message());
        if (value > static_cast<std::uint64_t>(std::numeric_limits<std::int64_t>::max())) {
          if (foreign == Foreign::kSkip) return std::nullopt;
          fail(node,
               where,
               "expected an integer that fits int64, found " + std::to_string(value),
               "store it as a float or a string");
        }
        return static_cast<std::int64_t>(value);
      }
      std::int64_t value = 0;
      if (H5Aread(attribute.get(), H5T_NATIVE_INT64, &value) < 0)
        fail(node, where, "could not read the integer" + hdf5_message());
      return value;
    }
    case H5T_FLOAT: {
      double value = 0;
      if (H5Aread(attribute.get(), H5T_NATIVE_DOUBLE, &value) < 0)
        fail(node, where, "could not read the float" + hdf5_message());
      return value;
    }
    case H5T_STRING:
      return read_string(node, where, attribute, type);
    case H5T_ENUM:
      // A flag may be a numpy bool: it reads as the integer 0 or 1.
      if (const std::optional<std::int64_t> flag = bool_enum_value(node, where, attribute, type))
        return *flag;
      [[fallthrough]];
    default:
      if (foreign == Foreign::kSkip) return std::nullopt;
      fail(node,
           where,
           "expected an integer, float, string or bool, found " + class_text(type_class),
           "store structured values as separate attributes");
  }
}

}  // namespace

std::string Hdf5Node::child_path(const std::string& name) const {
  return path == "/" ? "/" + name : path + "/" + name;
}

std::string Hdf5Node::attribute_where(const std::string& name) const {
  return "attribute \"" + name + "\" of " + path;
}

void fail(const Hdf5Node& node,
          const std::string& where,
          const std::string& problem,
          const std::string& hint) {
  throw FileError(node.file, where, problem, hint);
}

std::string hdf5_message() {
  std::string message;
  const H5E_walk2_t innermost = [](unsigned n, const H5E_error2_t* error, void* data) -> herr_t {
    if (n == 0 && error != nullptr && error->desc != nullptr)
      *static_cast<std::string*>(data) = error->desc;
    return 0;
  };
  H5Ewalk2(H5E_DEFAULT, H5E_WALK_UPWARD, innermost, &message);
  return message.empty() ? std::string() : " (HDF5: " + message + ")";
}

std::string index_name(std::size_t index) {
  std::string digits = std::to_string(index);
  if (digits.size() < 3) digits.insert(0, 3 - digits.size(), '0');
  return digits;
}

std::string shape_text(const std::vector<hsize_t>& dims) {
  if (dims.empty()) return "() (a scalar)";
  std::string text = "(";
  for (std::size_t k = 0; k < dims.size(); ++k)
    text += (k > 0 ? ", " : "") + std::to_string(dims[k]);
  return text + (dims.size() == 1 ? ",)" : ")");
}

Hdf5Node open_file_for_reading(const fs::path& file, const std::string& what) {
  silence_hdf5_errors();
  Hdf5Node root{file, "/", {}};
  std::error_code ec;
  const fs::file_status status = fs::status(file, ec);
  if (!fs::exists(status))
    fail(root, "/", "no such file; expected " + what, "check the path and the working directory");
  if (fs::is_directory(status)) fail(root, "/", "expected " + what + ", found a directory");
  const htri_t is_hdf5 = H5Fis_hdf5(file.c_str());
  if (is_hdf5 == 0)
    fail(root,
         "/",
         "expected " + what + " (HDF5), found a file without the HDF5 signature",
         "is it a CSV, BVH or truncated file? docs/file_formats.md shows how to write one "
         "with h5py");
  if (is_hdf5 < 0)
    fail(root, "/", "could not read the file" + hdf5_message(), "check its permissions");
  root.handle = file_handle(H5Fopen(file.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT));
  if (!root.handle) fail(root, "/", "could not open the HDF5 file" + hdf5_message());
  return root;
}

void check_format(const Hdf5Node& root, const std::string& format, std::int64_t version) {
  const std::string set_it = "set f.attrs['format'] = '" + format + "'";
  const std::optional<AttributeValue> found = read_attribute(root, "format");
  if (!found)
    fail(root,
         root.attribute_where("format"),
         "missing; expected the string \"" + format + "\"",
         "not a locoid file? " + set_it);
  const std::string* text = std::get_if<std::string>(&*found);
  if (text == nullptr)
    fail(root, root.attribute_where("format"), "expected a string, found a number", set_it);
  if (*text != format) {
    std::string hint = set_it;
    if (text->starts_with("locoid-"))
      hint = "this is a " + *text + " file, not a " + format + " file; check the argument order";
    fail(root,
         root.attribute_where("format"),
         "expected \"" + format + "\", found \"" + *text + "\"",
         hint);
  }
  const std::optional<AttributeValue> found_version = read_attribute(root, "version");
  const std::string version_hint = "set f.attrs['version'] = " + std::to_string(version);
  if (!found_version)
    fail(root,
         root.attribute_where("version"),
         "missing; expected the integer " + std::to_string(version),
         version_hint);
  const std::int64_t* number = std::get_if<std::int64_t>(&*found_version);
  if (number == nullptr)
    fail(root,
         root.attribute_where("version"),
         "expected the integer " + std::to_string(version) + ", found a " +
             (std::holds_alternative<double>(*found_version) ? "float" : "string"),
         version_hint + " (an integer)");
  if (*number != version)
    fail(root,
         root.attribute_where("version"),
         "expected version " + std::to_string(version) + ", found version " +
             std::to_string(*number),
         *number > version ? "written by a newer locoid; upgrade this reader"
                           : "written by an older tool; rewrite it");
}

bool has_member(const Hdf5Node& parent, const std::string& name) {
  const htri_t exists = H5Lexists(parent.handle.get(), name.c_str(), H5P_DEFAULT);
  if (exists < 0)
    fail(parent, parent.child_path(name), "could not look up the link" + hdf5_message());
  return exists > 0;
}

Hdf5Node open_group(const Hdf5Node& parent, const std::string& name, const std::string& hint) {
  Hdf5Handle group = open_object(parent, name, H5I_GROUP, hint);
  return Hdf5Node{parent.file, parent.child_path(name), std::move(group)};
}

std::optional<Hdf5Node> open_optional_group(const Hdf5Node& parent, const std::string& name) {
  if (!has_member(parent, name)) return std::nullopt;
  return open_group(parent, name);
}

std::vector<std::string> indexed_members(const Hdf5Node& group, const std::string& what) {
  H5G_info_t info{};
  if (H5Gget_info(group.handle.get(), &info) < 0)
    fail(group, group.path, "could not list the members" + hdf5_message());
  std::vector<std::pair<unsigned long, std::string>> members;
  for (hsize_t k = 0; k < info.nlinks; ++k) {
    const ssize_t length = H5Lget_name_by_idx(
        group.handle.get(), ".", H5_INDEX_NAME, H5_ITER_INC, k, nullptr, 0, H5P_DEFAULT);
    if (length < 0) fail(group, group.path, "could not list the members" + hdf5_message());
    std::string name(static_cast<std::size_t>(length) + 1, '\0');
    H5Lget_name_by_idx(group.handle.get(),
                       ".",
                       H5_INDEX_NAME,
                       H5_ITER_INC,
                       k,
                       name.data(),
                       name.size(),
                       H5P_DEFAULT);
    name.resize(static_cast<std::size_t>(length));
    const bool decimal =
        !name.empty() && name.size() <= 9 &&
        std::all_of(name.begin(), name.end(), [](char c) { return c >= '0' && c <= '9'; });
    if (!decimal)
      fail(group,
           group.child_path(name),
           "expected only members named by a decimal " + what + " index (000, 001, ...), found \"" +
               name + "\"",
           "number them 000, 001, ... in " + what + " order");
    members.emplace_back(std::stoul(name), name);
  }
  std::sort(members.begin(), members.end());
  std::vector<std::string> names;
  for (std::size_t k = 0; k < members.size(); ++k) {
    if (members[k].first != k) {
      const bool duplicate = k > 0 && members[k].first == members[k - 1].first;
      fail(group,
           group.child_path(members[k].second),
           duplicate ? "duplicate " + what + " index: \"" + members[k - 1].second + "\" and \"" +
                           members[k].second + "\" are both " + std::to_string(members[k].first)
                     : "expected " + what + " " + index_name(k) + " next, found " +
                           index_name(members[k].first) + " (indices start at 0, without gaps)",
           "number them 000, 001, ... in " + what + " order");
    }
    names.push_back(members[k].second);
  }
  return names;
}

Eigen::MatrixXd read_samples(const Hdf5Node& parent,
                             const std::string& name,
                             const std::string& shape_name) {
  Hdf5Handle dataset;
  const std::vector<hsize_t> dims = open_float_dataset(parent, name, 2, shape_name, dataset);
  // A C-order (N, k) array is the memory of a column-major k x N matrix.
  Eigen::MatrixXd samples(to_index(dims[1]), to_index(dims[0]));
  read_doubles(parent, name, dataset, samples.data(), samples.size());
  return samples;
}

SampleArray open_samples(const Hdf5Node& parent,
                         const std::string& name,
                         const std::string& shape_name) {
  SampleArray array;
  const std::vector<hsize_t> dims = open_float_dataset(parent, name, 2, shape_name, array.dataset);
  array.samples = to_index(dims[0]);
  array.channels = to_index(dims[1]);
  return array;
}

namespace {

// The rows first .. first + count - 1 of an (N, channels) array: the file-side selection and the
// matching memory space of a hyperslab transfer.
struct RowSelection {
  Hdf5Handle file_space, memory_space;
};

RowSelection select_rows(const Hdf5Node& parent,
                         const std::string& name,
                         const SampleArray& array,
                         Eigen::Index first,
                         Eigen::Index count) {
  const std::string where = parent.child_path(name);
  if (first < 0 || count < 0 || first + count > array.samples)
    throw std::logic_error(where + ": rows " + std::to_string(first) + " + " +
                           std::to_string(count) + " outside (" + std::to_string(array.samples) +
                           ", ...) (bug in locoid)");
  RowSelection out{dataspace_handle(H5Dget_space(array.dataset.get())), {}};
  const hsize_t start[2] = {static_cast<hsize_t>(first), 0};
  const hsize_t size[2] = {static_cast<hsize_t>(count), static_cast<hsize_t>(array.channels)};
  out.memory_space = dataspace_handle(H5Screate_simple(2, size, nullptr));
  if (!out.file_space || !out.memory_space ||
      H5Sselect_hyperslab(out.file_space.get(), H5S_SELECT_SET, start, nullptr, size, nullptr) < 0)
    fail(parent, where, "could not select rows for a chunked transfer" + hdf5_message());
  return out;
}

}  // namespace

void read_sample_rows(const Hdf5Node& parent,
                      const std::string& name,
                      const SampleArray& array,
                      Eigen::Index first,
                      Eigen::MatrixXd& out) {
  if (out.size() == 0) return;  // nothing to read (m = 0 has no columns); HDF5 needs no buffer
  const RowSelection rows = select_rows(parent, name, array, first, out.cols());
  // A C-order (count, channels) block is the memory of a column-major channels x count matrix.
  if (H5Dread(array.dataset.get(),
              H5T_NATIVE_DOUBLE,
              rows.memory_space.get(),
              rows.file_space.get(),
              H5P_DEFAULT,
              out.data()) < 0)
    fail(parent,
         parent.child_path(name),
         "could not read rows " + std::to_string(first) + ".." +
             std::to_string(first + out.cols() - 1) + hdf5_message(),
         "the dataset may use a filter this HDF5 library lacks (h5py's lzf): use gzip or none");
}

SampleArray create_samples(const Hdf5Node& parent,
                           const std::string& name,
                           Eigen::Index samples,
                           Eigen::Index channels,
                           Eigen::Index chunk_rows,
                           int gzip_level) {
  const std::string where = parent.child_path(name);
  const hsize_t dims[2] = {static_cast<hsize_t>(samples), static_cast<hsize_t>(channels)};
  const Hdf5Handle space = dataspace_handle(H5Screate_simple(2, dims, nullptr));
  const Hdf5Handle dcpl = creation_plist(H5P_DATASET_CREATE);
  if (!space || !dcpl) fail(parent, where, "could not prepare the dataset" + hdf5_message());
  // HDF5 chunks must not be empty: an (N, 0) array (no inputs) stays contiguous.
  if (samples > 0 && channels > 0) {
    const hsize_t chunk[2] = {
        static_cast<hsize_t>(std::clamp<Eigen::Index>(chunk_rows, 1, samples)),
        static_cast<hsize_t>(channels)};
    if (H5Pset_chunk(dcpl.get(), 2, chunk) < 0)
      fail(parent, where, "could not set the chunk shape" + hdf5_message());
    if (gzip_level > 0 && H5Pset_deflate(dcpl.get(), static_cast<unsigned>(gzip_level)) < 0)
      fail(parent,
           where,
           "could not set gzip compression" + hdf5_message(),
           "this HDF5 library may lack the deflate filter: write without compression");
  }
  SampleArray array{dataset_handle(H5Dcreate2(parent.handle.get(),
                                              name.c_str(),
                                              H5T_IEEE_F64LE,
                                              space.get(),
                                              H5P_DEFAULT,
                                              dcpl.get(),
                                              H5P_DEFAULT)),
                    samples,
                    channels};
  if (!array.dataset) fail(parent, where, "could not create the dataset" + hdf5_message());
  return array;
}

void write_sample_rows(const Hdf5Node& parent,
                       const std::string& name,
                       const SampleArray& array,
                       Eigen::Index first,
                       const Eigen::MatrixXd& rows) {
  if (rows.size() == 0) return;
  const RowSelection selection = select_rows(parent, name, array, first, rows.cols());
  if (H5Dwrite(array.dataset.get(),
               H5T_NATIVE_DOUBLE,
               selection.memory_space.get(),
               selection.file_space.get(),
               H5P_DEFAULT,
               rows.data()) < 0)
    fail(parent,
         parent.child_path(name),
         "could not write the values" + hdf5_message(),
         "is the disk full?");
}

Eigen::MatrixXd read_matrix(const Hdf5Node& parent,
                            const std::string& name,
                            const std::string& shape_name) {
  Hdf5Handle dataset;
  const std::vector<hsize_t> dims = open_float_dataset(parent, name, 2, shape_name, dataset);
  RowMajorMatrix matrix(to_index(dims[0]), to_index(dims[1]));
  read_doubles(parent, name, dataset, matrix.data(), matrix.size());
  return matrix;
}

Eigen::VectorXd read_vector(const Hdf5Node& parent,
                            const std::string& name,
                            const std::string& shape_name) {
  Hdf5Handle dataset;
  const std::vector<hsize_t> dims = open_float_dataset(parent, name, 1, shape_name, dataset);
  Eigen::VectorXd vector(to_index(dims[0]));
  read_doubles(parent, name, dataset, vector.data(), vector.size());
  return vector;
}

std::optional<AttributeValue> read_attribute(const Hdf5Node& node, const std::string& name) {
  const std::string where = node.attribute_where(name);
  const htri_t exists = H5Aexists(node.handle.get(), name.c_str());
  if (exists < 0) fail(node, where, "could not look up the attribute" + hdf5_message());
  if (exists == 0) return std::nullopt;
  const Hdf5Handle attribute =
      attribute_handle(H5Aopen(node.handle.get(), name.c_str(), H5P_DEFAULT));
  if (!attribute) fail(node, where, "could not open the attribute" + hdf5_message());
  return read_attribute_value(node, where, attribute, Foreign::kFail);
}

Attributes read_attributes(const Hdf5Node& node) {
  std::vector<std::string> names;
  const H5A_operator2_t collect = [](hid_t, const char* name, const H5A_info_t*, void* data) {
    static_cast<std::vector<std::string>*>(data)->emplace_back(name);
    return herr_t{0};
  };
  hsize_t position = 0;
  if (H5Aiterate2(node.handle.get(), H5_INDEX_NAME, H5_ITER_INC, &position, collect, &names) < 0)
    fail(node, node.path, "could not list the attributes" + hdf5_message());
  Attributes attributes;
  for (const std::string& name : names) {
    const Hdf5Handle attribute =
        attribute_handle(H5Aopen(node.handle.get(), name.c_str(), H5P_DEFAULT));
    const std::string where = node.attribute_where(name);
    if (!attribute) fail(node, where, "could not open the attribute" + hdf5_message());
    if (std::optional<AttributeValue> value =
            read_attribute_value(node, where, attribute, Foreign::kSkip))
      attributes.emplace(name, std::move(*value));
  }
  return attributes;
}

std::string read_string_attribute(const Hdf5Node& node,
                                  const std::string& name,
                                  const std::string& hint) {
  const std::optional<AttributeValue> value = read_attribute(node, name);
  if (!value) fail(node, node.attribute_where(name), "missing; expected a string", hint);
  const std::string* text = std::get_if<std::string>(&*value);
  if (text == nullptr)
    fail(node, node.attribute_where(name), "expected a string, found a number", hint);
  return *text;
}

std::optional<double> read_number_attribute(const Hdf5Node& node, const std::string& name) {
  const std::optional<AttributeValue> value = read_attribute(node, name);
  if (!value) return std::nullopt;
  if (const double* real = std::get_if<double>(&*value)) return *real;
  if (const std::int64_t* integer = std::get_if<std::int64_t>(&*value))
    return static_cast<double>(*integer);
  fail(node,
       node.attribute_where(name),
       "expected a number, found the string \"" + std::get<std::string>(*value) + "\"",
       "write it as a float, e.g. attrs['" + name + "'] = 0.01");
}

void write_atomically(const fs::path& file, const std::function<void(const Hdf5Node&)>& body) {
  silence_hdf5_errors();
  write_file_atomic(file, [&](const fs::path& temporary) {
    Hdf5Node root{file, "/", {}};
    // Closing fails (instead of silently keeping the file open) if a handle leaked.
    const Hdf5Handle fapl = plist_handle(H5Pcreate(H5P_FILE_ACCESS));
    if (!fapl || H5Pset_fclose_degree(fapl.get(), H5F_CLOSE_SEMI) < 0)
      fail(root, "/", "could not prepare the file access properties" + hdf5_message());
    root.handle = file_handle(H5Fcreate(temporary.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, fapl.get()));
    if (!root.handle) {
      const fs::path directory = file.has_parent_path() ? file.parent_path() : fs::path(".");
      fail(root,
           "/",
           "could not create the temporary file " + temporary.string() + hdf5_message(),
           "check that the directory " + directory.string() + " exists and is writable");
    }
    body(root);
    if (!root.handle.close())
      fail(root,
           "/",
           "could not finish writing " + temporary.string() + hdf5_message(),
           "is the disk full?");
  });
}

Hdf5Node create_group(const Hdf5Node& parent, const std::string& name) {
  const Hdf5Handle gcpl = creation_plist(H5P_GROUP_CREATE);
  Hdf5Handle group = group_handle(
      H5Gcreate2(parent.handle.get(), name.c_str(), H5P_DEFAULT, gcpl.get(), H5P_DEFAULT));
  if (!group) fail(parent, parent.child_path(name), "could not create the group" + hdf5_message());
  return Hdf5Node{parent.file, parent.child_path(name), std::move(group)};
}

void write_samples(const Hdf5Node& parent,
                   const std::string& name,
                   const Eigen::MatrixXd& samples) {
  // The column-major channels x N matrix is the C-order (N, channels) array, byte for byte.
  const hsize_t dims[2] = {static_cast<hsize_t>(samples.cols()),
                           static_cast<hsize_t>(samples.rows())};
  write_doubles(parent, name, 2, dims, samples.data(), samples.size());
}

void write_matrix(const Hdf5Node& parent, const std::string& name, const Eigen::MatrixXd& matrix) {
  const RowMajorMatrix c_order = matrix;
  const hsize_t dims[2] = {static_cast<hsize_t>(matrix.rows()),
                           static_cast<hsize_t>(matrix.cols())};
  write_doubles(parent, name, 2, dims, c_order.data(), c_order.size());
}

void write_vector(const Hdf5Node& parent, const std::string& name, const Eigen::VectorXd& vector) {
  const hsize_t dims[1] = {static_cast<hsize_t>(vector.size())};
  write_doubles(parent, name, 1, dims, vector.data(), vector.size());
}

void write_attribute(const Hdf5Node& node, const std::string& name, const AttributeValue& value) {
  const std::string where = node.attribute_where(name);
  const Hdf5Handle space = dataspace_handle(H5Screate(H5S_SCALAR));
  Hdf5Handle file_type, memory_type;
  const void* data = nullptr;
  const char* text = nullptr;
  if (const std::int64_t* integer = std::get_if<std::int64_t>(&value)) {
    file_type = datatype_handle(H5Tcopy(H5T_STD_I64LE));
    memory_type = datatype_handle(H5Tcopy(H5T_NATIVE_INT64));
    data = integer;
  } else if (const double* real = std::get_if<double>(&value)) {
    file_type = datatype_handle(H5Tcopy(H5T_IEEE_F64LE));
    memory_type = datatype_handle(H5Tcopy(H5T_NATIVE_DOUBLE));
    data = real;
  } else {
    // Variable-length UTF-8: h5py's own encoding of a Python str.
    file_type = datatype_handle(H5Tcopy(H5T_C_S1));
    if (file_type && (H5Tset_size(file_type.get(), H5T_VARIABLE) < 0 ||
                      H5Tset_cset(file_type.get(), H5T_CSET_UTF8) < 0))
      fail(node, where, "could not prepare a string type" + hdf5_message());
    memory_type = datatype_handle(H5Tcopy(file_type.get()));
    text = std::get<std::string>(value).c_str();
    data = &text;
  }
  if (!space || !file_type || !memory_type)
    fail(node, where, "could not prepare the attribute" + hdf5_message());
  const Hdf5Handle attribute = attribute_handle(H5Acreate2(
      node.handle.get(), name.c_str(), file_type.get(), space.get(), H5P_DEFAULT, H5P_DEFAULT));
  if (!attribute) fail(node, where, "could not create the attribute" + hdf5_message());
  if (H5Awrite(attribute.get(), memory_type.get(), data) < 0)
    fail(node, where, "could not write the attribute" + hdf5_message());
}

void write_attributes(const Hdf5Node& node, const Attributes& attributes) {
  for (const auto& [name, value] : attributes) write_attribute(node, name, value);
}

}  // namespace locoid::io::detail
