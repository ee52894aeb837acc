/// @file
/// The real-data folder the tests read (daisy/, mocap/; docs/data.md): $LOCOID_DATA when it is
/// set, so that one environment variable points a built tree at another folder (CI runs the
/// tests once more with it naming a folder that does not exist), else the CMake cache variable
/// LOCOID_DATA_DIR. Tests that need a file skip when it is not there.
#pragma once

#include <cstdlib>
#include <filesystem>

namespace locoid::test {

inline std::filesystem::path data_dir() {
  const char* env = std::getenv("LOCOID_DATA");
  return env != nullptr && *env != '\0' ? std::filesystem::path(env)
                                        : std::filesystem::path(LOCOID_DATA_DIR);
}

}  // namespace locoid::test
