// app/bvh: info finds the pelvis, chains and unit of a procedural walk; convert resamples and
// reorders, and writes nothing for a bad rate.

#include "app/bvh.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <stdexcept>

#include "app/synth.hpp"
#include "tests/app/support.hpp"

namespace locoid::app {
namespace {

TEST(Bvh, InfoAndConvertOfAProceduralWalk) {
  const test::ScratchDir dir("bvh");
  SynthWalkRequest walk;
  walk.output = dir / "w.bvh";  // 60 fps, the canonical skeleton, metres
  run_synth_walk(walk);

  const BvhInfoResult info = run_bvh_info({.file = walk.output});
  EXPECT_EQ(info.chains.naming, "locoid");
  EXPECT_GE(info.chains.pelvis, 0);
  EXPECT_EQ(info.units.unit, "m");

  BvhConvertRequest convert{.input = walk.output, .output = dir / "c.bvh", .fps = 30};
  convert.order = EulerOrder::kXYZ;
  const BvhConvertResult converted = run_bvh_convert(convert);
  const io::BvhFile back = io::read_bvh(convert.output);
  EXPECT_EQ(back.motion.frames(), converted.bvh.motion.frames());
  EXPECT_NEAR(back.motion.frame_time_s, 1.0 / 30, 1e-12);
  EXPECT_NEAR(converted.bvh.motion.frames(), info.bvh.motion.frames() / 2.0, 1.0);

  convert.output = dir / "bad.bvh";
  convert.fps = -30;
  EXPECT_THROW(run_bvh_convert(convert), std::invalid_argument);
  EXPECT_FALSE(std::filesystem::exists(convert.output));
}

}  // namespace
}  // namespace locoid::app
