// app/view on procedural walks written by app/synth: the page embeds each file's BVH text, frame
// count, frame time and seconds, and its gait figures as metrics/gait_metrics measures them;
// bad input fails with one line naming the file, and leaves an older page as it was.

#include "app/view.hpp"

#include <gtest/gtest.h>

#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>

#include "app/synth.hpp"
#include "reference/io/atomic_file.hpp"
#include "reference/io/bvh.hpp"
#include "reference/skeleton/chains.hpp"
#include "reference/skeleton/motion_ops.hpp"
#include "tests/app/support.hpp"

namespace locoid::app {
namespace {

using nlohmann::json;
using test::invalid_argument_of;

std::string read_text(const std::string& file) {
  std::ifstream in(file);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

/// The page's embedded data: the JSON of <script type="application/json" id="view-data">.
json page_data(const std::string& page) {
  const std::string open = "<script type=\"application/json\" id=\"view-data\">";
  const std::size_t from = page.find(open);
  if (from == std::string::npos) return nullptr;
  const std::size_t begin = from + open.size();
  return json::parse(page.substr(begin, page.find("</script>", begin) - begin));
}

/// A procedural walk on a 4 m line at 30 fps, written as BVH.
std::string walk_file(const test::ScratchDir& dir, const std::string& name) {
  SynthWalkRequest r;
  r.fps = 30;
  r.walker.path.segments = {LineSegment{4.0}};
  r.walker.speed_m_s = 1.0;
  r.output = dir / name;
  run_synth_walk(r);
  return r.output;
}

/// `file` resampled to 120 fps, written as `name`: the same seconds in four times the frames.
std::string at_120_fps(const test::ScratchDir& dir,
                       const std::string& file,
                       const std::string& name) {
  const io::BvhFile bvh = io::read_bvh(file);
  io::write_bvh_file(dir / name, bvh.skeleton, resample(bvh.skeleton, bvh.motion, 1.0 / 120));
  return dir / name;
}

class View : public ::testing::Test {
 protected:
  test::ScratchDir dir_{"view"};
};

TEST_F(View, ThePageEmbedsEveryFileAndItsFigures) {
  // The same 4 m walk at 30 and at 120 fps: other frame counts, the same seconds.
  const std::string walk = walk_file(dir_, "walk.bvh");
  const std::string capture = at_120_fps(dir_, walk, "capture.bvh");
  const ViewResult result =
      run_view({.walk = walk, .captures = {capture}, .output = dir_ / "page.html"});
  ASSERT_EQ(result.files.size(), 2u);
  const std::string page = read_text(dir_ / "page.html");
  const json data = page_data(page);
  ASSERT_TRUE(data.is_object()) << "no view-data in the page";
  ASSERT_EQ(data["files"].size(), 2u);
  ASSERT_EQ(data["player"].size(), 2u);
  for (std::size_t k = 0; k < 2; ++k) {
    const std::string file = k == 0 ? walk : capture;
    const json& f = data["files"][k];
    const io::BvhFile bvh = io::read_bvh(file);
    EXPECT_EQ(f["file"], file);
    EXPECT_EQ(f["role"], k == 0 ? "walk" : "capture");
    EXPECT_EQ(f["frames"], bvh.motion.frames());
    EXPECT_DOUBLE_EQ(f["frame_time_s"].get<double>(), bvh.motion.frame_time_s);
    EXPECT_DOUBLE_EQ(f["duration_s"].get<double>(),
                     bvh.motion.frame_time_s * (bvh.motion.frames() - 1));
    // The player gets the file's own text, byte for byte.
    EXPECT_EQ(data["player"][k]["text"], read_text(file)) << file;
    // The figures are gait_metrics' on the file's own floor.
    const ChainAssignment chains = assign_chains(bvh.skeleton, &bvh.motion);
    const double mpu = estimate_units(bvh.skeleton, bvh.motion, chains).meters_per_unit;
    const json figures =
        gait_figures_json(metrics::gait_metrics(bvh.skeleton, chains, bvh.motion, mpu));
    EXPECT_EQ(json::parse(f["gait"].dump()), json::parse(figures.dump())) << file;
  }
  const int frames = data["files"][0]["frames"];
  EXPECT_GT(frames, 4 * 30);  // 4 m at 1 m/s, and a last step
  EXPECT_EQ(data["files"][1]["frames"], 4 * (frames - 1) + 1);
  EXPECT_NEAR(data["files"][0]["duration_s"].get<double>(),
              data["files"][1]["duration_s"].get<double>(),
              1e-9);
  // Self-contained: three.js and the player inline, the filmstrip an inline PNG, nothing fetched.
  EXPECT_NE(page.find("REVISION"), std::string::npos);  // three.min.js
  EXPECT_NE(page.find("LocoidPlayer"), std::string::npos);
  EXPECT_NE(page.find("src=\"data:image/png;base64,"), std::string::npos);
  EXPECT_EQ(page.find("<script src="), std::string::npos);
  EXPECT_EQ(page.find("src=\"http"), std::string::npos);
  EXPECT_EQ(page.find("href=\"http"), std::string::npos);
}

TEST_F(View, BadInputNamesTheFileAndLeavesTheOldPage) {
  const std::string walk = walk_file(dir_, "walk.bvh");
  const std::string page = dir_ / "page.html";
  io::write_text_atomic(page, "older page");
  const std::string missing = dir_ / "missing.bvh";
  EXPECT_EQ(
      invalid_argument_of([&] { run_view({.walk = walk, .captures = {missing}, .output = page}); }),
      "view: " + missing +
          ": expected a BVH file, found no such file (hint: check the path; captures are "
          "BVH files of any skeleton)");
  const std::string text = dir_ / "text.bvh";
  io::write_text_atomic(text, "a note, not a BVH\n");
  try {
    run_view({.walk = text, .output = page});
    ADD_FAILURE() << "a text file was viewed";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(text + ": line 1: expected HIERARCHY"), std::string::npos)
        << e.what();
  }
  const std::string empty = dir_ / "empty.bvh";
  std::string header = read_text(walk);
  header = header.substr(0, header.find("MOTION")) + "MOTION\nFrames: 0\nFrame Time: 0.0333333\n";
  io::write_text_atomic(empty, header);
  EXPECT_EQ(
      invalid_argument_of([&] { run_view({.walk = walk, .captures = {empty}, .output = page}); }),
      "view: " + empty +
          ": expected a motion of at least 3 frames, found 0 (hint: a BVH with its MOTION "
          "section, e.g. from locoid walk)");
  EXPECT_NE(invalid_argument_of([&] {
              run_view({.walk = walk, .output = dir_ / "page.txt"});
            }).find("expected a page name ending in .html, found '.txt'"),
            std::string::npos);
  EXPECT_EQ(read_text(page), "older page");
}

}  // namespace
}  // namespace locoid::app
