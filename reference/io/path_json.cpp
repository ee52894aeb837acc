#include "reference/io/path_json.hpp"

#include <cmath>
#include <fstream>
#include <initializer_list>
#include <numbers>
#include <sstream>
#include <stdexcept>
#include <string>

namespace locoid::io {
namespace {

constexpr double kRadPerDeg = std::numbers::pi / 180.0;

// Reads one JSON value, naming it by its path inside the file in every error.
class Reader {
 public:
  explicit Reader(const std::filesystem::path& file) : file_(file) {}

  [[noreturn]] void fail(const std::string& field,
                         const std::string& expected,
                         const std::string& got,
                         const std::string& hint) const {
    throw FileError(
        file_, field.empty() ? "top level" : field, "expected " + expected + ", got " + got, hint);
  }

  static std::string describe(const nlohmann::json& value) {
    std::string text = value.dump();
    if (text.size() > 40) text = text.substr(0, 37) + "...";
    return std::string(value.type_name()) + " " + text;
  }

  const nlohmann::json& object(const nlohmann::json& value,
                               const std::string& field,
                               std::initializer_list<const char*> allowed) const {
    if (!value.is_object())
      fail(field, "an object", describe(value), "see docs/locomotion_data.md");
    for (const auto& [key, item] : value.items()) {
      bool known = false;
      std::string names;
      for (const char* name : allowed) {
        known = known || key == name;
        names += (names.empty() ? "" : ", ") + std::string(name);
      }
      if (!known)
        fail(field.empty() ? key : field + "." + key,
             "one of the keys " + names,
             "the unknown key \"" + key + "\"",
             "keys are case-sensitive");
    }
    return value;
  }

  double number(const nlohmann::json& value,
                const std::string& field,
                const std::string& unit) const {
    if (!value.is_number()) fail(field, "a number of " + unit, describe(value), "write e.g. 2.5");
    return value.get<double>();
  }

  double positive(const nlohmann::json& value, const std::string& field) const {
    const double v = number(value, field, "metres");
    if (!(v > 0) || !std::isfinite(v))
      fail(field,
           "a positive number of metres",
           describe(value),
           "lengths and radii are > 0; the sign of angle_deg says left or right");
    return v;
  }

  Eigen::Vector2d point(const nlohmann::json& value, const std::string& field) const {
    if (!value.is_array() || value.size() != 2)
      fail(field, "a point [x, y] in metres", describe(value), "two numbers, e.g. [1.0, 0.5]");
    return {number(value[0], field + "[0]", "metres"), number(value[1], field + "[1]", "metres")};
  }

  const nlohmann::json& member(const nlohmann::json& object,
                               const char* key,
                               const std::string& field) const {
    const auto it = object.find(key);
    if (it == object.end())
      fail(field + "." + key, "the key \"" + std::string(key) + "\"", "nothing", "it is required");
    return *it;
  }

 private:
  std::filesystem::path file_;
};

PathSegment read_segment(const Reader& r, const nlohmann::json& value, const std::string& field) {
  r.object(value, field, {"line", "arc", "bezier"});
  if (value.size() != 1)
    r.fail(field,
           "exactly one of \"line\", \"arc\", \"bezier\"",
           Reader::describe(value),
           "write each segment as its own object in the list");
  if (value.contains("line")) {
    const std::string f = field + ".line";
    const auto& line = r.object(value["line"], f, {"length"});
    return LineSegment{r.positive(r.member(line, "length", f), f + ".length")};
  }
  if (value.contains("arc")) {
    const std::string f = field + ".arc";
    const auto& arc = r.object(value["arc"], f, {"radius", "angle_deg"});
    const double radius = r.positive(r.member(arc, "radius", f), f + ".radius");
    const auto& angle_json = r.member(arc, "angle_deg", f);
    const double angle_deg = r.number(angle_json, f + ".angle_deg", "degrees");
    if (angle_deg == 0 || !std::isfinite(angle_deg))
      r.fail(f + ".angle_deg",
             "a non-zero angle in degrees",
             Reader::describe(angle_json),
             "> 0 turns left, < 0 turns right");
    return ArcSegment{radius, angle_deg * kRadPerDeg};
  }
  const std::string f = field + ".bezier";
  const auto& bezier = r.object(value["bezier"], f, {"controls"});
  const auto& controls = r.member(bezier, "controls", f);
  if (!controls.is_array() || controls.size() != 3)
    r.fail(f + ".controls",
           "three points [[x1, y1], [x2, y2], [x3, y3]]",
           Reader::describe(controls),
           "P0 is the segment's start and is not written");
  BezierSegment segment;
  for (std::size_t i = 0; i < 3; ++i)
    segment.controls[i] = r.point(controls[i], f + ".controls[" + std::to_string(i) + "]");
  try {
    validate(Path{{}, {segment}});
  } catch (const std::invalid_argument&) {
    r.fail(f + ".controls",
           "a curve of non-zero length",
           Reader::describe(controls),
           "the controls are relative to the segment's start: all [0, 0] is no curve");
  }
  return segment;
}

}  // namespace

Path parse_path_json(std::string_view text, const std::filesystem::path& name) {
  nlohmann::json root;
  try {
    root = nlohmann::json::parse(text.begin(), text.end());
  } catch (const nlohmann::json::parse_error& e) {
    // Line and column of the byte where parsing stopped.
    const std::size_t at = std::min<std::size_t>(e.byte == 0 ? 0 : e.byte - 1, text.size());
    std::size_t line = 1, column = 1;
    for (std::size_t i = 0; i < at; ++i) {
      column = text[i] == '\n' ? 1 : column + 1;
      line += text[i] == '\n' ? 1 : 0;
    }
    throw FileError(name,
                    "line " + std::to_string(line) + " column " + std::to_string(column),
                    "expected JSON, got a syntax error",
                    "the file must be one JSON object");
  } catch (const nlohmann::json::out_of_range& e) {
    // A number beyond double's range (1e400): nlohmann reports it as out_of_range 406, without a
    // position (found by fuzz/path_json_fuzzer.cpp).
    throw FileError(name,
                    "a number",
                    std::string("expected a number within double's range, got: ") + e.what(),
                    "metres and degrees of a walking path are far below 1e300");
  }
  const Reader r(name);
  r.object(root, "", {"start", "segments"});
  Path path;
  if (root.contains("start")) {
    const auto& start = r.object(root["start"], "start", {"position", "heading_deg"});
    if (start.contains("position"))
      path.start.position = r.point(start["position"], "start.position");
    if (start.contains("heading_deg"))
      path.start.heading_rad =
          r.number(start["heading_deg"], "start.heading_deg", "degrees") * kRadPerDeg;
  }
  const auto it = root.find("segments");
  if (it == root.end() || !it->is_array() || it->empty())
    r.fail("segments",
           "a non-empty list of segments",
           it == root.end() ? std::string("nothing") : Reader::describe(*it),
           R"(e.g. "segments": [{"line": {"length": 5.0}}])");
  for (std::size_t k = 0; k < it->size(); ++k)
    path.segments.push_back(read_segment(r, (*it)[k], "segments[" + std::to_string(k) + "]"));
  // Finite values can still make an infinite path: a Bezier control at 1e130 m overflows the
  // length integral (found by fuzz/path_json_fuzzer.cpp), and a walk along it has no frame count.
  const double length_m = SampledPath(path).length_m();
  if (!std::isfinite(length_m))
    r.fail("segments",
           "a path of finite length",
           "a length of " + std::to_string(length_m) + " m",
           "coordinates of a walking path are metres; check for a stray exponent");
  return path;
}

Path read_path_json(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw FileError(file, "file", "cannot be opened for reading", "check the path");
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad()) throw FileError(file, "file", "cannot be read", "check the path");
  return parse_path_json(text.str(), file);
}

nlohmann::json path_to_json(const Path& path) {
  nlohmann::json segments = nlohmann::json::array();
  for (const PathSegment& segment : path.segments) {
    if (const auto* line = std::get_if<LineSegment>(&segment)) {
      segments.push_back({{"line", {{"length", line->length_m}}}});
    } else if (const auto* arc = std::get_if<ArcSegment>(&segment)) {
      segments.push_back(
          {{"arc", {{"radius", arc->radius_m}, {"angle_deg", arc->angle_rad / kRadPerDeg}}}});
    } else {
      nlohmann::json controls = nlohmann::json::array();
      for (const Eigen::Vector2d& p : std::get<BezierSegment>(segment).controls)
        controls.push_back({p.x(), p.y()});
      segments.push_back({{"bezier", {{"controls", controls}}}});
    }
  }
  return {{"start",
           {{"position", {path.start.position.x(), path.start.position.y()}},
            {"heading_deg", path.start.heading_rad / kRadPerDeg}}},
          {"segments", segments}};
}

}  // namespace locoid::io
