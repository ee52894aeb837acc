/// @file
/// The shared Bandai walks (../shared/data/mocap/bandai_namco_dataset2, PROVENANCE.md) for the
/// locomotion tests that need real captures; each test skips where the folder is absent.
#pragma once

#include <algorithm>
#include <cstddef>
#include <filesystem>
#include <vector>

#include "reference/io/bvh.hpp"
#include "reference/locomotion/learn.hpp"
#include "tests/data_dir.hpp"

namespace locoid::test {

/// The folder of the Bandai walks under the data folder (tests/data_dir.hpp).
inline std::filesystem::path bandai_dir() {
  return locoid::test::data_dir() / "mocap" / "bandai_namco_dataset2";
}

/// Its BVH files in name order (turn-left, turn-right, then walk_normal_001 .. 008); empty where
/// the folder is absent.
inline std::vector<std::filesystem::path> bandai_walk_files() {
  std::vector<std::filesystem::path> files;
  if (!std::filesystem::is_directory(bandai_dir())) return files;
  for (const auto& entry : std::filesystem::directory_iterator(bandai_dir()))
    if (entry.path().extension() == ".bvh") files.push_back(entry.path());
  std::sort(files.begin(), files.end());
  return files;
}

/// The first `count` of them (all by default) read as captures named by their file names.
inline std::vector<Capture> bandai_captures(std::size_t count = static_cast<std::size_t>(-1)) {
  std::vector<Capture> captures;
  for (const std::filesystem::path& file : bandai_walk_files()) {
    if (captures.size() == count) break;
    io::BvhFile f = io::read_bvh(file);
    captures.push_back({file.filename().string(), std::move(f.skeleton), std::move(f.motion)});
  }
  return captures;
}

}  // namespace locoid::test
