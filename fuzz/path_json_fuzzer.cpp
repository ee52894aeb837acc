// libFuzzer target for the walking-path JSON reader (fuzz/README.md). Every input must either parse
// or throw locoid::io::FileError; a parsed path must be one the path model accepts (SampledPath
// builds, its poses are finite) and must survive a JSON write -> read round trip unchanged in
// length. Anything else (a crash, a sanitizer report, another exception) is a bug.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string_view>

#include "reference/io/path_json.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  locoid::Path path;
  try {
    path = locoid::io::parse_path_json(text, "fuzz.json");
  } catch (const locoid::io::FileError&) {
    return 0;  // a clear error: fine
  }
  const locoid::SampledPath sampled(path);  // parse_path_json validated it: must not throw
  const double length = sampled.length_m();
  for (int k = 0; k <= 8; ++k) {
    const locoid::PathPose pose = sampled.at(length * k / 8.0);
    if (!pose.position.allFinite() || !std::isfinite(pose.heading_rad)) {
      std::fprintf(stderr, "a non-finite pose at %g of %g m\n", length * k / 8.0, length);
      std::abort();
    }
  }
  const std::string written = locoid::io::path_to_json(path).dump();
  const locoid::SampledPath back(locoid::io::parse_path_json(written, "rewritten.json"));
  if (std::abs(back.length_m() - length) > 1e-9 * (1 + length)) {
    std::fprintf(
        stderr, "round trip changed the length: %.17g -> %.17g\n", length, back.length_m());
    std::abort();
  }
  return 0;
}
