// libFuzzer target for the dataset and model readers (fuzz/README.md). Raw bytes almost never
// make an HDF5 file, and mutating whole files mostly exercises the HDF5 library itself; here the
// input is a recipe instead. Its bytes choose, one decision at a time, the root attributes
// (format, version, dt: present or not, of the right or a wrong type or value), the groups
// (/experiments or /model, members named 000.. or otherwise), and each dataset's rank, shape,
// element type (float64, float32, int32, a string) and values (NaN and Inf among them). The file
// is built in memory with HDF5's core driver, written out once, and read by io::read_dataset,
// io::DatasetReader (every experiment read in two pieces) and io::read_model. Every reader must
// either accept the file or throw io::FileError; a dataset read_dataset accepts, DatasetReader
// must accept with the same shapes. Anything else (a crash, a sanitizer report, another
// exception) is a bug.
#include <hdf5.h>
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <limits>
#include <string>
#include <vector>

#include "reference/io/dataset_reader.hpp"
#include "reference/io/file_error.hpp"
#include "reference/io/hdf5_files.hpp"

namespace {

/// The recipe: bytes consumed one decision at a time; past the end every decision is 0.
class Recipe {
 public:
  Recipe(const std::uint8_t* data, std::size_t size) : data_(data), size_(size) {}
  unsigned byte() { return at_ < size_ ? data_[at_++] : 0u; }
  unsigned below(unsigned n) { return byte() % n; }
  double value() {
    switch (below(8)) {
      case 0:
        return std::numeric_limits<double>::quiet_NaN();
      case 1:
        return std::numeric_limits<double>::infinity();
      case 2:
        return 0.0;
      default:
        return (static_cast<double>(byte()) - 128.0) / 16.0;
    }
  }

 private:
  const std::uint8_t* data_;
  std::size_t size_, at_ = 0;
};

void string_attribute(hid_t where, const char* name, const std::string& text) {
  const hid_t type = H5Tcopy(H5T_C_S1);
  H5Tset_size(type, text.size() + 1);
  const hid_t space = H5Screate(H5S_SCALAR);
  const hid_t attr = H5Acreate2(where, name, type, space, H5P_DEFAULT, H5P_DEFAULT);
  H5Awrite(attr, type, text.c_str());
  H5Aclose(attr);
  H5Sclose(space);
  H5Tclose(type);
}

void number_attribute(hid_t where, const char* name, hid_t type, const void* value) {
  const hid_t space = H5Screate(H5S_SCALAR);
  const hid_t attr = H5Acreate2(where, name, type, space, H5P_DEFAULT, H5P_DEFAULT);
  H5Awrite(attr, type, value);
  H5Aclose(attr);
  H5Sclose(space);
}

// A root or group attribute `name`: absent, the right string, another string, an integer.
void text_attribute(Recipe& r, hid_t where, const char* name, const char* right) {
  const std::int64_t number = 1;
  switch (r.below(5)) {
    case 0:
      return;
    case 1:
      string_attribute(where, name, "something-else");
      return;
    case 2:
      number_attribute(where, name, H5T_NATIVE_INT64, &number);
      return;
    default:
      string_attribute(where, name, right);
  }
}

// `version` (and the model's `seconds`, `dt`): absent, 1, another integer, a double, a string.
void numeric_attribute(Recipe& r, hid_t where, const char* name) {
  const std::int64_t one = 1, other = static_cast<std::int64_t>(r.byte()) - 2;
  const double real = r.value();
  switch (r.below(6)) {
    case 0:
      return;
    case 1:
      number_attribute(where, name, H5T_NATIVE_INT64, &other);
      return;
    case 2:
      number_attribute(where, name, H5T_NATIVE_DOUBLE, &real);
      return;
    case 3:
      string_attribute(where, name, "1");
      return;
    default:
      number_attribute(where, name, H5T_NATIVE_INT64, &one);
  }
}

// A dataset `name` in `where`: rank 0-3, each extent 0-6 (rows up to 40), an element type and
// values from the recipe.
void dataset(Recipe& r, hid_t where, const char* name) {
  const int rank = static_cast<int>(r.below(8) < 6 ? 2 : r.below(4));
  hsize_t dims[3] = {1, 1, 1};
  hsize_t count = 1;
  for (int d = 0; d < rank; ++d) {
    dims[d] = d == 0 ? r.below(41) : r.below(7);
    count *= dims[d];
  }
  const hid_t space = rank == 0 ? H5Screate(H5S_SCALAR) : H5Screate_simple(rank, dims, nullptr);
  const unsigned kind = r.below(8);
  if (kind == 0) {  // a string dataset
    const hid_t type = H5Tcopy(H5T_C_S1);
    H5Tset_size(type, 4);
    const hid_t set = H5Dcreate2(where, name, type, space, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
    std::vector<char> text(4 * count, 'x');
    if (count > 0) H5Dwrite(set, type, H5S_ALL, H5S_ALL, H5P_DEFAULT, text.data());
    H5Dclose(set);
    H5Tclose(type);
  } else {
    const hid_t type =
        kind == 1 ? H5T_NATIVE_INT32 : (kind == 2 ? H5T_IEEE_F32BE : H5T_NATIVE_DOUBLE);
    const hid_t set = H5Dcreate2(where, name, type, space, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
    std::vector<double> values(count);
    for (double& v : values) v = r.value();
    if (count > 0) H5Dwrite(set, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, values.data());
    H5Dclose(set);
  }
  H5Sclose(space);
}

// A member name: 000, 001, ... as the contract says, or a wrong one.
std::string member_name(Recipe& r, unsigned index) {
  char text[16];
  switch (r.below(8)) {
    case 0:
      return "x" + std::to_string(index);
    case 1:
      std::snprintf(text, sizeof text, "%u", index + 1);
      return text;
    default:
      std::snprintf(text, sizeof text, "%03u", index);
      return text;
  }
}

// A group of 0-3 members, each a group of the given datasets (or a dataset where a group is due).
void members(Recipe& r, hid_t parent, const char* group, const std::vector<const char*>& fields) {
  const hid_t g = H5Gcreate2(parent, group, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
  const unsigned count = r.below(4);
  for (unsigned k = 0; k < count; ++k) {
    const std::string name = member_name(r, k);
    if (H5Lexists(g, name.c_str(), H5P_DEFAULT) > 0) continue;
    if (fields.empty() || r.below(10) == 0) {
      dataset(r, g, name.c_str());
      continue;
    }
    const hid_t member = H5Gcreate2(g, name.c_str(), H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
    for (const char* field : fields)
      if (r.below(8) != 0) dataset(r, member, field);
    H5Gclose(member);
  }
  H5Gclose(g);
}

// The recipe's file, built in memory (core driver, no backing store) and written to `path`.
bool build_file(Recipe& r, const std::string& path) {
  const hid_t fapl = H5Pcreate(H5P_FILE_ACCESS);
  H5Pset_fapl_core(fapl, 64 * 1024, 0);
  const hid_t file = H5Fcreate("fuzz-in-memory.h5", H5F_ACC_TRUNC, H5P_DEFAULT, fapl);
  H5Pclose(fapl);
  if (file < 0) return false;
  const bool model = r.below(2) == 1;
  text_attribute(r, file, "format", model ? "locoid-model" : "locoid-dataset");
  numeric_attribute(r, file, "version");
  if (model) {
    text_attribute(r, file, "implementation", "fuzz");
    numeric_attribute(r, file, "seconds");
    const hid_t g = H5Gcreate2(file, "model", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
    for (const char* m : {"A", "B", "C", "D", "singular_values"})
      if (r.below(8) != 0) dataset(r, g, m);
    if (r.below(2) == 1) members(r, g, "x0", {});
    H5Gclose(g);
  } else {
    numeric_attribute(r, file, "dt");
    if (r.below(8) != 0) members(r, file, "experiments", {"u", "y", "x0"});
    if (r.below(4) == 0) {
      const hid_t g = H5Gcreate2(file, "truth", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
      for (const char* m : {"A", "B", "C", "D"})
        if (r.below(6) != 0) dataset(r, g, m);
      H5Gclose(g);
    }
  }
  H5Fflush(file, H5F_SCOPE_GLOBAL);
  const ssize_t size = H5Fget_file_image(file, nullptr, 0);
  std::vector<char> image(size > 0 ? static_cast<std::size_t>(size) : 0);
  if (size > 0) H5Fget_file_image(file, image.data(), image.size());
  H5Fclose(file);
  if (image.empty()) return false;
  std::FILE* out = std::fopen(path.c_str(), "wb");
  if (!out) return false;
  const bool written = std::fwrite(image.data(), 1, image.size(), out) == image.size();
  return std::fclose(out) == 0 && written;
}

[[noreturn]] void bug(const char* what, const std::exception* e = nullptr) {
  std::fprintf(stderr, "%s%s%s\n", what, e ? ": " : "", e ? e->what() : "");
  std::abort();
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const std::string path =
      "/dev/shm/locoid-hdf5-fuzz-" + std::to_string(static_cast<long>(getpid())) + ".h5";
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);  // the readers report; HDF5 itself stays quiet
  Recipe recipe(data, size);
  if (!build_file(recipe, path)) return 0;
  bool whole_ok = false;
  locoid::io::DatasetFile whole;
  try {
    whole = locoid::io::read_dataset(path);
    whole_ok = true;
  } catch (const locoid::io::FileError&) {
  } catch (const std::exception& e) {
    bug("read_dataset threw something other than FileError", &e);
  }
  try {
    // The chunked reader checks samples as it reads them and ignores /truth, so it may accept a
    // file read_dataset refused; where both accept, they must agree.
    const locoid::io::DatasetReader reader(path);
    locoid::Experiment piece;
    for (std::size_t j = 0; j < reader.experiments(); ++j) {
      const Eigen::Index N = reader.samples(j), half = N / 2;
      reader.read(j, 0, half, piece);
      reader.read(j, half, N - half, piece);
      if (whole_ok &&
          (j >= whole.experiments.size() || piece.y.rows() != whole.experiments[j].y.rows() ||
           N != whole.experiments[j].samples()))
        bug("the two dataset readers disagree on an experiment's shape");
    }
    if (whole_ok && reader.experiments() != whole.experiments.size())
      bug("the two dataset readers disagree on the number of experiments");
  } catch (const locoid::io::FileError&) {
    if (whole_ok) bug("DatasetReader refused a file read_dataset accepted");
  } catch (const std::exception& e) {
    bug("DatasetReader threw something other than FileError", &e);
  }
  try {
    (void)locoid::io::read_model(path);
  } catch (const locoid::io::FileError&) {
  } catch (const std::exception& e) {
    bug("read_model threw something other than FileError", &e);
  }
  return 0;
}
