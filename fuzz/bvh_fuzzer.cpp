// libFuzzer target for the BVH reader (fuzz/README.md). Every input must either parse or throw
// locoid::io::FileError; a parsed file must survive chain assignment (or a clear
// std::invalid_argument), the units estimate, and a bit-exact write -> read round trip. Anything
// else (a crash, a sanitizer report, another exception) is a bug.
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <stdexcept>
#include <string_view>

#include "reference/io/bvh.hpp"
#include "reference/skeleton/chains.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  locoid::io::BvhReadOptions options;
  options.max_frames = 100000;
  options.max_joints = 2000;
  locoid::io::BvhFile f;
  try {
    f = locoid::io::parse_bvh(text, "fuzz.bvh", options);
  } catch (const locoid::io::FileError&) {
    return 0;  // a clear error: fine
  }
  try {
    const locoid::ChainAssignment ch = locoid::assign_chains(f.skeleton, &f.motion);
    (void)locoid::estimate_units(f.skeleton, f.motion, ch);
  } catch (const std::invalid_argument&) {
    // not a human skeleton: a clear error, fine
  }
  const std::string written = locoid::io::to_bvh_string(f.skeleton, f.motion);
  const locoid::io::BvhFile back = locoid::io::parse_bvh(written, "rewritten.bvh", options);
  if (back.skeleton.size() != f.skeleton.size() || back.motion.values != f.motion.values ||
      back.motion.frame_time_s != f.motion.frame_time_s) {
    std::fprintf(stderr, "round trip changed the file\n");
    std::abort();
  }
  for (int j = 0; j < f.skeleton.size(); ++j)
    if (back.skeleton.joint(j).name != f.skeleton.joint(j).name ||
        back.skeleton.joint(j).offset != f.skeleton.joint(j).offset) {
      std::fprintf(stderr, "round trip changed joint %d\n", j);
      std::abort();
    }
  return 0;
}
