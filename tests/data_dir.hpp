/// @file
/// The real-data folder the tests read (daisy/, mocap/; docs/data.md): $LOCOID_DATA when it is
/// set, so that one environment variable points a built tree at another folder or at none
/// (`LOCOID_DATA=/missing ctest`), else the CMake cache variable LOCOID_DATA_DIR. Tests that need
/// a file skip when it is not there. CI runs them once more as a clone without data sees them
/// (scripts/in_clean_clone.sh).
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
