#include "reference/io/bvh.hpp"

#include <gtest/gtest.h>
#include <rapidcheck/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

namespace locoid::io {
namespace {

const char* kSmall = R"(HIERARCHY
ROOT Hips
{
	OFFSET 0 0 0
	CHANNELS 6 Xposition Yposition Zposition Zrotation Xrotation Yrotation
	JOINT Left Up Leg
	{
		OFFSET 1 -1 0
		CHANNELS 3 Zrotation Yrotation Xrotation
		End Site
		{
			OFFSET 0 -4 1
		}
	}
	JOINT Spine
	{
		OFFSET 0 1 0
		CHANNELS 2 Xrotation Zrotation
	}
}
MOTION
Frames: 2
Frame Time: 0.0333333
0 9 0 10 20 30 1 2 3 4 5
0.5 9.1 -0.2 11 19 -179 1e-3 -2.5 3 4 +5
)";

// Replaces the first occurrence of `from` in kSmall.
std::string small_with(const std::string& from, const std::string& to) {
  std::string s = kSmall;
  const auto pos = s.find(from);
  EXPECT_NE(pos, std::string::npos) << from;
  return s.replace(pos, from.size(), to);
}

// Parses text that must fail; returns the message and checks it names `line`.
std::string error_of(const std::string& text, int line) {
  try {
    parse_bvh(text, "bad.bvh");
  } catch (const FileError& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find("bad.bvh: line " + std::to_string(line) + ":"), std::string::npos) << msg;
    return msg;
  }
  ADD_FAILURE() << "expected a FileError for:\n" << text;
  return {};
}

TEST(Bvh, ParsesASmallFile) {
  const BvhFile f = parse_bvh(kSmall, "small.bvh");
  ASSERT_EQ(f.skeleton.size(), 3);
  EXPECT_EQ(f.skeleton.joint(1).name, "Left Up Leg");
  EXPECT_EQ(f.skeleton.joint(1).parent, 0);
  EXPECT_EQ(f.skeleton.joint(2).parent, 0);
  EXPECT_EQ(*f.skeleton.joint(1).end_site, Eigen::Vector3d(0, -4, 1));
  EXPECT_EQ(rotation_order(f.skeleton.joint(0)), EulerOrder::kZXY);
  EXPECT_EQ(rotation_order(f.skeleton.joint(1)), EulerOrder::kZYX);
  EXPECT_EQ(f.skeleton.channel_count(), 11);
  EXPECT_EQ(f.motion.frames(), 2);
  EXPECT_DOUBLE_EQ(f.motion.frame_time_s, 0.0333333);
  EXPECT_EQ(f.motion.values(1, 5), -179);
  EXPECT_EQ(f.motion.values(1, 6), 1e-3);
  EXPECT_EQ(f.motion.values(1, 10), 5);
}

TEST(Bvh, RoundTripIsBitExactAndPrecisionIsHonoured) {
  const BvhFile f = parse_bvh(kSmall, "small.bvh");
  const BvhFile g = parse_bvh(to_bvh_string(f.skeleton, f.motion), "rewritten.bvh");
  EXPECT_EQ(g.motion.values, f.motion.values);
  EXPECT_EQ(g.motion.frame_time_s, f.motion.frame_time_s);
  for (int j = 0; j < f.skeleton.size(); ++j) {
    EXPECT_EQ(g.skeleton.joint(j).name, f.skeleton.joint(j).name);
    EXPECT_EQ(g.skeleton.joint(j).offset, f.skeleton.joint(j).offset);
    EXPECT_EQ(g.skeleton.joint(j).channels, f.skeleton.joint(j).channels);
    EXPECT_EQ(g.skeleton.joint(j).end_site, f.skeleton.joint(j).end_site);
  }
  Motion m = f.motion;
  m.values(0, 3) = 1.0 / 3.0;
  const BvhFile h = parse_bvh(to_bvh_string(f.skeleton, m, {.precision = 3}), "p3.bvh");
  EXPECT_EQ(h.motion.values(0, 3), 0.333);
}

TEST(Bvh, SkeletonNotInFileOrderIsWrittenConsistently) {
  // root, a, b, c (child of a): the file lists root, a, c, b; values must follow.
  Skeleton s;
  for (auto [name, parent] : {std::pair{"root", -1}, {"a", 0}, {"b", 0}, {"c", 1}}) {
    Joint j;
    j.name = name;
    j.parent = parent;
    j.channels = {Channel::kXrotation};
    s.add_joint(j);
  }
  Motion m;
  m.values = Eigen::RowVector4d(0, 1, 2, 3);
  const BvhFile g = parse_bvh(to_bvh_string(s, m), "order.bvh");
  for (const char* name : {"root", "a", "b", "c"}) {
    const int old_j = *s.find(name), new_j = *g.skeleton.find(name);
    EXPECT_EQ(g.motion.values(0, g.skeleton.first_channel(new_j)),
              m.values(0, s.first_channel(old_j)))
        << name;
  }
}

TEST(Bvh, ScaleOptionScalesLengthsOnly) {
  const BvhFile f = parse_bvh(kSmall, "small.bvh", {.scale = 0.01});
  EXPECT_DOUBLE_EQ(f.skeleton.joint(1).offset.x(), 0.01);
  EXPECT_DOUBLE_EQ(f.skeleton.joint(1).end_site->y(), -0.04);
  EXPECT_DOUBLE_EQ(f.motion.values(0, 1), 0.09);  // Yposition
  EXPECT_DOUBLE_EQ(f.motion.values(0, 3), 10);    // Zrotation unchanged
  EXPECT_THROW(parse_bvh(kSmall, "small.bvh", {.scale = -1}), FileError);
}

TEST(Bvh, AtomicFileWrite) {
  const BvhFile f = parse_bvh(kSmall, "small.bvh");
  const auto dir = std::filesystem::temp_directory_path() / "locoid_bvh_test";
  std::filesystem::create_directories(dir);
  const auto path = dir / "out.bvh";
  write_bvh_file(path, f.skeleton, f.motion);
  EXPECT_EQ(read_bvh(path).motion.values, f.motion.values);
  for (const auto& e : std::filesystem::directory_iterator(dir))
    EXPECT_EQ(e.path().filename(), "out.bvh") << "temporary file left behind";
  EXPECT_THROW(write_bvh_file(dir / "no_such_dir" / "x.bvh", f.skeleton, f.motion), FileError);
  EXPECT_THROW(read_bvh(dir / "missing.bvh"), FileError);
  std::filesystem::remove_all(dir);
}

TEST(BvhErrors, TruncatedFiles) {
  const std::string s = kSmall;
  error_of(s.substr(0, s.find("End Site")), 10);
  EXPECT_NE(error_of(s.substr(0, s.find("0.5 9.1")), 25).find("expected 2 frames, got 1"),
            std::string::npos);
  error_of(s.substr(0, s.find("Frame Time")), 23);
  error_of("", 1);
}

TEST(BvhErrors, ChannelCountDoesNotMatchTheMotionLines) {
  const std::string msg = error_of(small_with("1e-3 -2.5 3 4 +5", "1e-3 -2.5 3 4"), 25);
  EXPECT_NE(msg.find("has 10 values, expected 11"), std::string::npos) << msg;
  error_of(small_with("1e-3 -2.5 3 4 +5", "1e-3 -2.5 3 4 5 6"), 25);
  error_of(small_with("CHANNELS 2 Xrotation Zrotation", "CHANNELS 3 Xrotation Zrotation"), 18);
  error_of(small_with("CHANNELS 2", "CHANNELS 7"), 18);
  error_of(small_with("CHANNELS 2", "CHANNELS -1"), 18);
  error_of(small_with("Frames: 2", "Frames: 1"), 25);
}

TEST(BvhErrors, NonNumericNanInfAndOutOfRange) {
  EXPECT_NE(error_of(small_with("1e-3", "abc"), 25).find("non-numeric 'abc'"), std::string::npos);
  error_of(small_with("1e-3", "1.0x"), 25);
  EXPECT_NE(error_of(small_with("1e-3", "nan"), 25).find("NaN"), std::string::npos);
  error_of(small_with("1e-3", "-inf"), 25);
  error_of(small_with("1e-3", "1e999"), 25);
  error_of(small_with("OFFSET 1 -1 0", "OFFSET 1 NaN 0"), 8);
  error_of(small_with("Frame Time: 0.0333333", "Frame Time: 0"), 23);
  error_of(small_with("Frame Time: 0.0333333", "Frame Time: -1"), 23);
}

TEST(BvhErrors, UnknownChannelsDuplicatesAndNoRoot) {
  EXPECT_NE(error_of(small_with("Xrotation Zrotation", "Wrotation Zrotation"), 18)
                .find("unknown channel name 'Wrotation'"),
            std::string::npos);
  error_of(small_with("Xrotation Zrotation", "Zrotation Zrotation"), 18);
  EXPECT_NE(error_of(small_with("JOINT Spine", "JOINT Hips"), 15).find("duplicate joint name"),
            std::string::npos);
  EXPECT_NE(error_of(small_with("ROOT Hips", "JOINT Hips"), 2).find("expected ROOT"),
            std::string::npos);
  error_of("HIERARCHY\nMOTION\nFrames: 0\nFrame Time: 0.1\n", 2);
  error_of(small_with("MOTION", "ROOT Other\n{\nOFFSET 0 0 0\n}\nMOTION"), 21);
  error_of(small_with("OFFSET 0 1 0", "OFSET 0 1 0"), 17);
  error_of(small_with("HIERARCHY", "HIERARCH"), 1);
}

TEST(BvhErrors, AbsurdSizesAreRefusedBeforeAllocating) {
  EXPECT_NE(error_of(small_with("Frames: 2", "Frames: 1000000000"), 22).find("limit"),
            std::string::npos);
  // Below the limit but more than the bytes that follow could hold: refused at the Frames line.
  EXPECT_NE(error_of(small_with("Frames: 2", "Frames: 9000000"), 22).find("bytes follow"),
            std::string::npos);
  error_of(small_with("Frames: 2", "Frames: 99999999999999999999999"), 22);
  std::string deep = "HIERARCHY\nROOT r\n{\nOFFSET 0 0 0\n";
  for (int i = 0; i < 300; ++i) deep += "JOINT j" + std::to_string(i) + "\n{\nOFFSET 0 0 0\n";
  EXPECT_NE(error_of(deep, 4 + 3 * 256 + 1).find("nested deeper"), std::string::npos);
}

TEST(BvhErrors, DataAfterTheLastFrame) {
  error_of(std::string(kSmall) + "1 2 3\n", 26);
  EXPECT_NO_THROW(parse_bvh(std::string(kSmall) + "\n\n  \n", "blank.bvh"));
}

TEST(BvhRegressions, EveryKeptInputParsesOrFailsCleanly) {
  const std::filesystem::path dir = LOCOID_BVH_REGRESSIONS;
  int n = 0;
  for (const auto& e : std::filesystem::directory_iterator(dir)) {
    if (e.path().extension() != ".bvh-snippet") continue;  // hand-written, not captures
    ++n;
    try {
      const BvhFile f = read_bvh(e.path());
      const BvhFile g = parse_bvh(to_bvh_string(f.skeleton, f.motion), "rewritten");
      EXPECT_EQ(g.motion.values, f.motion.values) << e.path();
    } catch (const FileError&) {
    }
  }
  EXPECT_GT(n, 0) << "no regression inputs found in " << dir;
  RecordProperty("inputs", n);
}

RC_GTEST_PROP(BvhProperty, WriteReadIsBitExact, ()) {
  const int joints = *rc::gen::inRange(1, 8);
  // Joints in depth-first order (as a file stores them): each parent is on the current path.
  Skeleton s;
  std::vector<int> path;
  for (int j = 0; j < joints; ++j) {
    Joint joint;
    joint.name = std::string("j").append(std::to_string(j));
    if (j > 0) {
      const int keep = *rc::gen::inRange(1, static_cast<int>(path.size()) + 1);
      path.resize(static_cast<std::size_t>(keep));
      joint.parent = path.back();
    }
    path.push_back(j);
    joint.offset = Eigen::Vector3d(*rc::gen::arbitrary<double>(), 0.1 * j, -3.25);
    if (!joint.offset.allFinite()) joint.offset.x() = 1;
    // A random subset of the six channels, in a rotated order.
    const int shift = *rc::gen::inRange(0, 6);
    for (int k = 0; k < 6; ++k)
      if (*rc::gen::arbitrary<bool>())
        joint.channels.push_back(static_cast<Channel>((k + shift) % 6));
    if (*rc::gen::arbitrary<bool>()) joint.end_site = Eigen::Vector3d(1e-300, -0.0, 5e7);
    s.add_joint(joint);
  }
  Motion m;
  m.frame_time_s = 1.0 / *rc::gen::inRange(1, 500);
  const int frames = *rc::gen::inRange(0, 5);
  m.values.resize(frames, s.channel_count());
  for (int f = 0; f < frames; ++f)
    for (int c = 0; c < s.channel_count(); ++c) {
      const double v = *rc::gen::arbitrary<double>();
      m.values(f, c) = std::isfinite(v) ? v : 0.5;
    }
  const BvhFile g = parse_bvh(to_bvh_string(s, m), "property.bvh");
  RC_ASSERT(g.skeleton.size() == s.size());
  RC_ASSERT(g.motion.values == m.values);
  RC_ASSERT(g.motion.frame_time_s == m.frame_time_s);
  for (int j = 0; j < joints; ++j) {
    RC_ASSERT(g.skeleton.joint(j).parent == s.joint(j).parent);
    RC_ASSERT(g.skeleton.joint(j).offset == s.joint(j).offset);
    RC_ASSERT(g.skeleton.joint(j).channels == s.joint(j).channels);
  }
}

}  // namespace
}  // namespace locoid::io
