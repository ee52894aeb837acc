#include "suite/data_folder.hpp"

#include <cstdlib>
#include <string>

namespace locoid::suite {

namespace fs = std::filesystem;

namespace {

/// An environment variable's value, or "" when unset.
std::string env(const char* name) {
  const char* value = std::getenv(name);
  return value != nullptr ? value : "";
}

}  // namespace

std::vector<fs::path> data_folder_candidates() {
  if (const std::string named = env("LOCOID_DATA"); !named.empty()) return {fs::path(named)};
  std::vector<fs::path> folders = {fs::path(LOCOID_SOURCE_DIR) / ".." / "shared" / "data"};
  // The XDG base directory specification: $XDG_DATA_HOME, or ~/.local/share when it is unset.
  if (const std::string xdg = env("XDG_DATA_HOME"); !xdg.empty())
    folders.push_back(fs::path(xdg) / "locoid" / "data");
  else if (const std::string home = env("HOME"); !home.empty())
    folders.push_back(fs::path(home) / ".local" / "share" / "locoid" / "data");
  return folders;
}

std::optional<fs::path> find_data_folder() {
  for (const fs::path& folder : data_folder_candidates()) {
    std::error_code error;
    if (fs::is_directory(folder, error)) return fs::weakly_canonical(folder, error);
  }
  return std::nullopt;
}

}  // namespace locoid::suite
