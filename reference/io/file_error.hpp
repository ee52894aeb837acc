/// @file
/// The error every reader throws for a bad file: one line naming the file, where in it, what was
/// expected, what was found, and a hint.
#pragma once

#include <filesystem>
#include <stdexcept>
#include <string>

namespace locoid::io {

class FileError : public std::runtime_error {
 public:
  /// `where` is a path inside the file ("/experiments/003/u") or a line ("line 12").
  FileError(const std::filesystem::path& file,
            const std::string& where,
            const std::string& problem,
            const std::string& hint = {})
      : std::runtime_error(file.string() + ": " + where + ": " + problem +
                           (hint.empty() ? std::string() : " (hint: " + hint + ")")) {}
};

}  // namespace locoid::io
