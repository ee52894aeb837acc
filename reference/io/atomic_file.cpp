#include "reference/io/atomic_file.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstring>
#include <fstream>
#include <string>

#include "reference/io/file_error.hpp"

namespace locoid::io {
namespace fs = std::filesystem;
namespace {

// Distinct temporaries for concurrent writes of one file from several threads of a process.
std::atomic<unsigned> temporary_counter{0};

// fsync of a file or folder by name; false (errno set) on failure.
bool sync_path(const fs::path& path, int flags) {
  const int fd = ::open(path.c_str(), flags);
  if (fd < 0) return false;
  const bool synced = ::fsync(fd) == 0;
  const int saved = errno;
  ::close(fd);
  errno = saved;
  return synced;
}

}  // namespace

void write_file_atomic(const fs::path& file,
                       const std::function<void(const fs::path& temporary)>& fill) {
  const fs::path folder = file.has_parent_path() ? file.parent_path() : fs::path(".");
  fs::path temporary = file;
  temporary += ".tmp-" + std::to_string(::getpid()) + "-" + std::to_string(temporary_counter++);
  try {
    fill(temporary);
    if (!sync_path(temporary, O_RDONLY))
      throw FileError(file,
                      "write",
                      "could not sync " + temporary.string() + ": " + std::strerror(errno),
                      "is the disk full?");
    std::error_code ec;
    fs::rename(temporary, file, ec);
    if (ec)
      throw FileError(file,
                      "write",
                      "could not rename " + temporary.string() + " to the output: " + ec.message(),
                      "is the output a directory?");
  } catch (...) {
    std::error_code ignored;
    fs::remove(temporary, ignored);
    throw;
  }
  // The new name is only durable once the folder's entry is on disk.
  if (!sync_path(folder, O_RDONLY | O_DIRECTORY))
    throw FileError(
        file,
        "write",
        "written, but could not sync its folder " + folder.string() + ": " + std::strerror(errno));
}

void write_text_atomic(const fs::path& file, std::string_view text) {
  write_file_atomic(file, [&](const fs::path& temporary) {
    std::ofstream out(temporary, std::ios::binary | std::ios::trunc);
    if (!out)
      throw FileError(
          file,
          "write",
          "cannot create the temporary file " + temporary.string() + ": " + std::strerror(errno),
          "check that the folder exists and is writable");
    out.write(text.data(), static_cast<std::streamsize>(text.size()));
    out.close();
    if (!out)
      throw FileError(file, "write", "writing " + temporary.string() + " failed", "disk full?");
  });
}

}  // namespace locoid::io
