#include "cli/atomic_file.hpp"

#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <fstream>
#include <stdexcept>
#include <string>

namespace locoid::cli {

void write_text_atomic(const std::filesystem::path& file, std::string_view text) {
  const std::filesystem::path temporary =
      file.string() + ".tmp." + std::to_string(static_cast<long>(::getpid()));
  auto fail = [&](const std::string& what) {
    std::error_code ignored;
    std::filesystem::remove(temporary, ignored);
    throw std::runtime_error(file.string() + ": " + what);
  };
  {
    std::ofstream out(temporary, std::ios::binary | std::ios::trunc);
    if (!out) fail(std::string("cannot create a temporary file: ") + std::strerror(errno));
    out.write(text.data(), static_cast<std::streamsize>(text.size()));
    out.flush();
    if (!out) fail("write failed (disk full?)");
  }
  std::error_code error;
  std::filesystem::rename(temporary, file, error);
  if (error) fail("cannot rename the temporary file into place: " + error.message());
}

}  // namespace locoid::cli
