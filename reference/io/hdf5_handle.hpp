/// @file
/// RAII ownership of HDF5 identifiers (hid_t), so that no file, group, dataset, dataspace,
/// datatype, attribute or property list leaks when a reader or writer throws.
/// Internal to locoid_io and its tests; users of the file formats include hdf5_files.hpp only.
#pragma once

#include <hdf5.h>

#include <utility>

namespace locoid::io::detail {

/// Owns one HDF5 identifier and closes it with the matching H5?close when destroyed. Move-only.
/// A handle built from a negative id (an HDF5 call that failed) is invalid and closes nothing.
class Hdf5Handle {
 public:
  using Closer = herr_t (*)(hid_t);

  Hdf5Handle() = default;
  Hdf5Handle(hid_t id, Closer closer) noexcept : id_(id), closer_(closer) {}
  ~Hdf5Handle() { close(); }

  Hdf5Handle(const Hdf5Handle&) = delete;
  Hdf5Handle& operator=(const Hdf5Handle&) = delete;
  Hdf5Handle(Hdf5Handle&& other) noexcept
      : id_(std::exchange(other.id_, H5I_INVALID_HID)), closer_(other.closer_) {}
  Hdf5Handle& operator=(Hdf5Handle&& other) noexcept {
    if (this != &other) {
      close();
      id_ = std::exchange(other.id_, H5I_INVALID_HID);
      closer_ = other.closer_;
    }
    return *this;
  }

  hid_t get() const noexcept { return id_; }
  bool valid() const noexcept { return id_ >= 0; }
  explicit operator bool() const noexcept { return valid(); }

  /// Closes now. Returns false if HDF5 reported an error while closing (for a file: the final
  /// flush failed), true otherwise, including when there was nothing to close.
  bool close() noexcept {
    if (id_ < 0 || closer_ == nullptr) return true;
    const herr_t status = closer_(std::exchange(id_, H5I_INVALID_HID));
    return status >= 0;
  }

 private:
  hid_t id_ = H5I_INVALID_HID;
  Closer closer_ = nullptr;
};

inline Hdf5Handle file_handle(hid_t id) noexcept { return {id, H5Fclose}; }
inline Hdf5Handle group_handle(hid_t id) noexcept { return {id, H5Gclose}; }
inline Hdf5Handle dataset_handle(hid_t id) noexcept { return {id, H5Dclose}; }
inline Hdf5Handle dataspace_handle(hid_t id) noexcept { return {id, H5Sclose}; }
inline Hdf5Handle datatype_handle(hid_t id) noexcept { return {id, H5Tclose}; }
inline Hdf5Handle attribute_handle(hid_t id) noexcept { return {id, H5Aclose}; }
inline Hdf5Handle plist_handle(hid_t id) noexcept { return {id, H5Pclose}; }
/// For ids from H5Oopen, whose kind (group or dataset) is known only at run time.
inline Hdf5Handle object_handle(hid_t id) noexcept { return {id, H5Oclose}; }

/// Turns off HDF5's automatic printing of its error stack to stderr (process-wide); locoid
/// reports every failure itself as an io::FileError.
inline void silence_hdf5_errors() noexcept { H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr); }

}  // namespace locoid::io::detail
