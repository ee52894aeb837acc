/// @file
/// Shared pieces of the HDF5 file tests: a scratch directory per test, sample datasets and models,
/// a matcher for FileError messages, and raw HDF5 C API edits that turn a valid file into a
/// malformed one (one defect at a time).
#pragma once

#include <gtest/gtest.h>
#include <hdf5.h>
#include <unistd.h>

#include <Eigen/Core>
#include <filesystem>
#include <functional>
#include <random>
#include <string>
#include <vector>

#include "reference/io/file_error.hpp"
#include "reference/io/hdf5_detail.hpp"
#include "reference/io/hdf5_files.hpp"
#include "reference/io/hdf5_handle.hpp"

namespace locoid::io::testing {

namespace fs = std::filesystem;
using detail::Hdf5Handle;

/// A fresh directory per test, removed afterwards.
class Hdf5FileTest : public ::testing::Test {
 protected:
  void SetUp() override {
    const ::testing::TestInfo* info = ::testing::UnitTest::GetInstance()->current_test_info();
    dir_ = fs::temp_directory_path() / ("locoid-hdf5-" + std::to_string(::getpid()) + "-" +
                                        info->test_suite_name() + "-" + info->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override {
    std::error_code ignored;
    fs::remove_all(dir_, ignored);
  }
  fs::path path(const std::string& name) const { return dir_ / name; }
  /// Names of the entries of the scratch directory (to spot leftover temporaries).
  std::vector<std::string> entries() const {
    std::vector<std::string> names;
    for (const auto& entry : fs::directory_iterator(dir_)) names.push_back(entry.path().filename());
    std::sort(names.begin(), names.end());
    return names;
  }

  fs::path dir_;
};

inline Eigen::MatrixXd random_matrix(std::mt19937_64& rng, Eigen::Index rows, Eigen::Index cols) {
  std::normal_distribution<double> normal;
  Eigen::MatrixXd M(rows, cols);
  for (Eigen::Index k = 0; k < M.size(); ++k) M.data()[k] = normal(rng);
  return M;
}

inline StateSpaceModel random_model(std::mt19937_64& rng,
                                    Eigen::Index n,
                                    Eigen::Index m,
                                    Eigen::Index p) {
  return {random_matrix(rng, n, n),
          random_matrix(rng, n, m),
          random_matrix(rng, p, n),
          random_matrix(rng, p, m)};
}

/// Two or more experiments of different lengths, with truth, x0 on all but the last, and dt.
inline DatasetFile full_dataset(std::mt19937_64& rng,
                                Eigen::Index m = 2,
                                Eigen::Index p = 3,
                                Eigen::Index n = 4,
                                std::size_t experiments = 2) {
  DatasetFile d;
  for (std::size_t j = 0; j < experiments; ++j) {
    const Eigen::Index N = 20 + 7 * static_cast<Eigen::Index>(j);
    d.experiments.push_back({random_matrix(rng, m, N), random_matrix(rng, p, N)});
    if (j + 1 < experiments)
      d.x0.emplace_back(random_matrix(rng, n, 1).col(0));
    else
      d.x0.emplace_back(std::nullopt);
  }
  d.dt = 0.01;
  d.truth = random_model(rng, n, m, p);
  d.truth_attributes = {{"seed", std::int64_t{12345}},
                        {"snr_db", 30.5},
                        {"generator", std::string("random_stable_system")}};
  return d;
}

/// A model with x0 for two experiments, singular values, an operating point and attributes.
inline ModelFile full_model(std::mt19937_64& rng,
                            Eigen::Index n = 4,
                            Eigen::Index m = 2,
                            Eigen::Index p = 3) {
  ModelFile f;
  f.model = random_model(rng, n, m, p);
  f.x0 = {random_matrix(rng, n, 1).col(0), random_matrix(rng, n, 1).col(0)};
  f.singular_values = random_matrix(rng, 2 * n, 1).col(0).cwiseAbs();
  f.implementation = "reference";
  f.seconds = 0.125;
  f.operating_point.u_mean = random_matrix(rng, m, 1).col(0);
  f.operating_point.y_mean = random_matrix(rng, p, 1).col(0);
  f.attributes = {{"order", std::int64_t{4}},
                  {"block_rows", std::int64_t{10}},
                  {"condition", 1.5e8},
                  {"status", std::string("success")}};
  return f;
}

/// Runs `call`, expecting an io::FileError whose message contains every one of `parts`, and
/// no HDF5 object left open afterwards.
inline void expect_file_error(const std::function<void()>& call,
                              const std::vector<std::string>& parts) {
  try {
    call();
    ADD_FAILURE() << "expected io::FileError mentioning \"" << parts.front()
                  << "\", but nothing was thrown";
  } catch (const FileError& error) {
    const std::string message = error.what();
    for (const std::string& part : parts)
      EXPECT_NE(message.find(part), std::string::npos)
          << "message: " << message << "\n  lacks: " << part;
  } catch (const std::exception& error) {
    ADD_FAILURE() << "expected io::FileError, got another exception: " << error.what();
  }
  // The RAII handles closed every file, group, dataset and attribute on the way out.
  EXPECT_EQ(H5Fget_obj_count(H5F_OBJ_ALL, H5F_OBJ_ALL), 0) << "HDF5 objects leaked on throw";
}

// --- raw edits with the HDF5 C API ---------------------------------------------------------

/// Opens `file` read-write, runs `edit` on the file id, closes it (all edits check their calls).
inline void edit_file(const fs::path& file, const std::function<void(hid_t)>& edit) {
  detail::silence_hdf5_errors();
  Hdf5Handle f = detail::file_handle(H5Fopen(file.c_str(), H5F_ACC_RDWR, H5P_DEFAULT));
  ASSERT_TRUE(f.valid()) << "cannot open " << file;
  edit(f.get());
  ASSERT_TRUE(f.close());
}

inline void delete_link(const fs::path& file, const std::string& path) {
  edit_file(file, [&](hid_t f) { ASSERT_GE(H5Ldelete(f, path.c_str(), H5P_DEFAULT), 0) << path; });
}

inline void move_link(const fs::path& file, const std::string& from, const std::string& to) {
  edit_file(file, [&](hid_t f) {
    ASSERT_GE(H5Lmove(f, from.c_str(), f, to.c_str(), H5P_DEFAULT, H5P_DEFAULT), 0) << from;
  });
}

inline void hard_link(const fs::path& file, const std::string& target, const std::string& link) {
  edit_file(file, [&](hid_t f) {
    ASSERT_GE(H5Lcreate_hard(f, target.c_str(), f, link.c_str(), H5P_DEFAULT, H5P_DEFAULT), 0);
  });
}

inline void make_group(const fs::path& file, const std::string& path) {
  edit_file(file, [&](hid_t f) {
    Hdf5Handle g =
        detail::group_handle(H5Gcreate2(f, path.c_str(), H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT));
    ASSERT_TRUE(g.valid()) << path;
  });
}

/// Replaces (or creates) the dataset `path` with `values` (C order) of shape `dims`, stored
/// with the file type `file_type` (e.g. H5T_IEEE_F32LE, H5T_STD_I32LE).
inline void put_dataset(const fs::path& file,
                        const std::string& path,
                        const std::vector<hsize_t>& dims,
                        const std::vector<double>& values,
                        hid_t file_type = H5T_IEEE_F64LE) {
  edit_file(file, [&](hid_t f) {
    if (H5Lexists(f, path.c_str(), H5P_DEFAULT) > 0) {
      ASSERT_GE(H5Ldelete(f, path.c_str(), H5P_DEFAULT), 0);
    }
    Hdf5Handle space = detail::dataspace_handle(
        dims.empty() ? H5Screate(H5S_SCALAR)
                     : H5Screate_simple(static_cast<int>(dims.size()), dims.data(), nullptr));
    Hdf5Handle d = detail::dataset_handle(
        H5Dcreate2(f, path.c_str(), file_type, space.get(), H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT));
    ASSERT_TRUE(d.valid()) << path;
    if (!values.empty()) {
      ASSERT_GE(H5Dwrite(d.get(), H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, values.data()),
                0);
    }
  });
}

/// Reads a float64 dataset raw, in file (C) order, without any locoid code.
inline std::vector<double> raw_doubles(const fs::path& file, const std::string& path) {
  std::vector<double> values;
  edit_file(file, [&](hid_t f) {
    Hdf5Handle d = detail::dataset_handle(H5Dopen2(f, path.c_str(), H5P_DEFAULT));
    ASSERT_TRUE(d.valid()) << path;
    Hdf5Handle space = detail::dataspace_handle(H5Dget_space(d.get()));
    values.resize(static_cast<std::size_t>(H5Sget_simple_extent_npoints(space.get())));
    if (!values.empty()) {
      ASSERT_GE(H5Dread(d.get(), H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, values.data()),
                0);
    }
  });
  return values;
}

/// The dims of a dataset, read without locoid code.
inline std::vector<hsize_t> raw_dims(const fs::path& file, const std::string& path) {
  std::vector<hsize_t> dims;
  edit_file(file, [&](hid_t f) {
    Hdf5Handle d = detail::dataset_handle(H5Dopen2(f, path.c_str(), H5P_DEFAULT));
    ASSERT_TRUE(d.valid()) << path;
    Hdf5Handle space = detail::dataspace_handle(H5Dget_space(d.get()));
    dims.resize(static_cast<std::size_t>(H5Sget_simple_extent_ndims(space.get())));
    H5Sget_simple_extent_dims(space.get(), dims.data(), nullptr);
  });
  return dims;
}

inline void remove_attribute(const fs::path& file,
                             const std::string& object,
                             const std::string& name) {
  edit_file(file, [&](hid_t f) {
    ASSERT_GE(H5Adelete_by_name(f, object.c_str(), name.c_str(), H5P_DEFAULT), 0) << name;
  });
}

/// Replaces (or creates) a scalar attribute with `value` of memory type `memory_type` stored
/// as `file_type`; `dims` non-empty makes it an array attribute filled with `value`.
inline void put_attribute(const fs::path& file,
                          const std::string& object,
                          const std::string& name,
                          hid_t file_type,
                          hid_t memory_type,
                          const void* value,
                          hsize_t array_size = 0) {
  edit_file(file, [&](hid_t f) {
    if (H5Aexists_by_name(f, object.c_str(), name.c_str(), H5P_DEFAULT) > 0) {
      ASSERT_GE(H5Adelete_by_name(f, object.c_str(), name.c_str(), H5P_DEFAULT), 0);
    }
    Hdf5Handle space = detail::dataspace_handle(
        array_size == 0 ? H5Screate(H5S_SCALAR) : H5Screate_simple(1, &array_size, nullptr));
    Hdf5Handle a = detail::attribute_handle(H5Acreate_by_name(f,
                                                              object.c_str(),
                                                              name.c_str(),
                                                              file_type,
                                                              space.get(),
                                                              H5P_DEFAULT,
                                                              H5P_DEFAULT,
                                                              H5P_DEFAULT));
    ASSERT_TRUE(a.valid()) << name;
    ASSERT_GE(H5Awrite(a.get(), memory_type, value), 0);
  });
}

inline void put_int_attribute(const fs::path& file,
                              const std::string& object,
                              const std::string& name,
                              std::int64_t value) {
  put_attribute(file, object, name, H5T_STD_I64LE, H5T_NATIVE_INT64, &value);
}

inline void put_double_attribute(const fs::path& file,
                                 const std::string& object,
                                 const std::string& name,
                                 double value) {
  put_attribute(file, object, name, H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, &value);
}

/// A string attribute, variable-length (as h5py writes a str) or fixed-length, null-padded to
/// `fixed_size` bytes (as MATLAB and h5py's np.bytes_ write).
inline void put_string_attribute(const fs::path& file,
                                 const std::string& object,
                                 const std::string& name,
                                 const std::string& value,
                                 std::size_t fixed_size = 0) {
  Hdf5Handle type = detail::datatype_handle(H5Tcopy(H5T_C_S1));
  H5Tset_cset(type.get(), H5T_CSET_UTF8);
  if (fixed_size == 0) {
    H5Tset_size(type.get(), H5T_VARIABLE);
    const char* text = value.c_str();
    put_attribute(file, object, name, type.get(), type.get(), &text);
  } else {
    H5Tset_size(type.get(), fixed_size);
    H5Tset_strpad(type.get(), H5T_STR_NULLPAD);
    std::string padded = value;
    padded.resize(fixed_size, '\0');
    put_attribute(file, object, name, type.get(), type.get(), padded.data());
  }
}

}  // namespace locoid::io::testing
