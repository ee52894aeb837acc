#include "reference/io/path_json.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <string>

namespace locoid::io {
namespace {

std::string error_of(const std::string& text) {
  try {
    parse_path_json(text, "walk.json");
  } catch (const FileError& e) {
    return e.what();
  }
  return "no error";
}

TEST(PathJson, ReadsTheDocumentedExample) {
  const Path p = parse_path_json(R"({"start": {"position": [1, 2], "heading_deg": 90},
      "segments": [{"line": {"length": 5.0}}, {"arc": {"radius": 2.0, "angle_deg": -45}},
                   {"bezier": {"controls": [[1, 0], [2, 1], [3, 1]]}}]})",
                                 "walk.json");
  EXPECT_EQ(p.start.position, Eigen::Vector2d(1, 2));
  EXPECT_DOUBLE_EQ(p.start.heading_rad, std::numbers::pi / 2);
  ASSERT_EQ(p.segments.size(), 3u);
  EXPECT_DOUBLE_EQ(std::get<LineSegment>(p.segments[0]).length_m, 5.0);
  EXPECT_DOUBLE_EQ(std::get<ArcSegment>(p.segments[1]).radius_m, 2.0);
  EXPECT_DOUBLE_EQ(std::get<ArcSegment>(p.segments[1]).angle_rad, -std::numbers::pi / 4);
  EXPECT_EQ(std::get<BezierSegment>(p.segments[2]).controls[1], Eigen::Vector2d(2, 1));
}

TEST(PathJson, StartIsOptional) {
  const Path p = parse_path_json(R"({"segments": [{"line": {"length": 1}}]})", "walk.json");
  EXPECT_EQ(p.start.position, Eigen::Vector2d::Zero());
  EXPECT_EQ(p.start.heading_rad, 0);
}

TEST(PathJson, ErrorsNameTheFileAndTheField) {
  EXPECT_EQ(
      error_of(
          R"({"segments": [{"line": {"length": 5}}, {"arc": {"radius": -2, "angle_deg": 90}}]})")
          .rfind("walk.json: segments[1].arc.radius: expected a positive number of metres, got "
                 "number -2",
                 0),
      0u);
  EXPECT_NE(error_of(R"({"segments": [{"arc": {"radius": 2, "angle_deg": 0}}]})")
                .find("segments[0].arc.angle_deg: expected a non-zero angle"),
            std::string::npos);
  EXPECT_NE(error_of(R"({"segments": [{"arc": {"radius": 2, "angle": 90}}]})")
                .find("segments[0].arc.angle: expected one of the keys radius, angle_deg"),
            std::string::npos);
  EXPECT_NE(error_of(R"({"segments": [{"arc": {"radius": 2}}]})")
                .find("segments[0].arc.angle_deg: expected the key \"angle_deg\""),
            std::string::npos);
  EXPECT_NE(error_of(R"({"segments": [{"line": {"length": "5"}}]})")
                .find("segments[0].line.length: expected a number of metres, got string \"5\""),
            std::string::npos);
  EXPECT_NE(
      error_of(R"({"segments": [{"line": {"length": 1}, "arc": {"radius": 1, "angle_deg": 9}}]})")
          .find("segments[0]: expected exactly one of"),
      std::string::npos);
  EXPECT_NE(error_of(R"({"segments": [{"bezier": {"controls": [[0, 0], [0, 0], [0, 0]]}}]})")
                .find("segments[0].bezier.controls: expected a curve of non-zero length"),
            std::string::npos);
  EXPECT_NE(error_of(R"({"segments": [{"bezier": {"controls": [[1, 0], [2]]}}]})")
                .find("segments[0].bezier.controls: expected three points"),
            std::string::npos);
  EXPECT_NE(error_of(R"({"segments": [{"bezier": {"controls": [[1, 0], [2, 1], [3]]}}]})")
                .find("segments[0].bezier.controls[2]: expected a point"),
            std::string::npos);
  EXPECT_NE(error_of(R"({"segments": []})").find("segments: expected a non-empty list"),
            std::string::npos);
  EXPECT_NE(error_of(R"({"start": {"heading": 3}, "segments": [{"line": {"length": 1}}]})")
                .find("start.heading: expected one of the keys position, heading_deg"),
            std::string::npos);
  EXPECT_NE(error_of("{\"segments\": [\n  {\"line\": {\"length\": 1}},\n  oops]}")
                .find("walk.json: line 3 column 3: expected JSON, got a syntax error"),
            std::string::npos);
  EXPECT_NE(error_of("[1, 2]").find("walk.json: top level: expected an object"), std::string::npos);
}

// Found by fuzz/path_json_fuzzer.cpp: a number beyond double's range escaped as nlohmann's
// out_of_range instead of a FileError naming the file.
TEST(PathJson, ANumberOverflowIsAFileError) {
  try {
    parse_path_json(R"({"segments": [{"line": {"length": 444444444e4444}}]})", "big.json");
    FAIL() << "a number overflow was accepted";
  } catch (const FileError& e) {
    EXPECT_NE(std::string(e.what()).find("big.json: a number: expected a number within double's"),
              std::string::npos)
        << e.what();
  }
}

// Found by fuzz/path_json_fuzzer.cpp: finite controls whose path length overflows to inf.
TEST(PathJson, APathOfInfiniteLengthIsAFileError) {
  try {
    parse_path_json(R"({"segments": [{"bezier": {"controls": [[1, 0], [2, 1], [2, 1.7e300]]}}]})",
                    "far.json");
    FAIL() << "an infinite path was accepted";
  } catch (const FileError& e) {
    EXPECT_NE(std::string(e.what()).find("far.json: segments: expected a path of finite length"),
              std::string::npos)
        << e.what();
  }
}

TEST(PathJson, MissingFileIsAFileError) {
  EXPECT_THROW(read_path_json("/nonexistent/walk.json"), FileError);
}

TEST(PathJson, WrittenPathReadsBack) {
  Path p;
  p.start = {{0.5, -1}, 0.25};
  p.segments = {
      LineSegment{2.5},
      ArcSegment{1.5, -1.0},
      BezierSegment{{Eigen::Vector2d(1, 0), Eigen::Vector2d(2, 0.5), Eigen::Vector2d(3, 1)}}};
  const auto file = std::filesystem::temp_directory_path() / "locoid_path_json_test.json";
  std::ofstream(file) << path_to_json(p).dump(2);
  const Path q = read_path_json(file);
  std::filesystem::remove(file);
  // Degrees and back: a few ulps.
  EXPECT_NEAR(q.start.heading_rad, 0.25, 1e-15);
  EXPECT_EQ(q.start.position, p.start.position);
  EXPECT_DOUBLE_EQ(std::get<LineSegment>(q.segments[0]).length_m, 2.5);
  EXPECT_NEAR(std::get<ArcSegment>(q.segments[1]).angle_rad, -1.0, 1e-15);
  EXPECT_EQ(std::get<BezierSegment>(q.segments[2]).controls[2], Eigen::Vector2d(3, 1));
}

}  // namespace
}  // namespace locoid::io
