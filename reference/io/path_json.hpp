/// @file
/// The path file of `locoid walk --path` and `locoid synth walk --path` (docs/locomotion_data.md):
/// a JSON object a person can write by hand, in metres and degrees (docs/locomotion_data.md):
///
///   {"start": {"position": [0, 0], "heading_deg": 0},
///    "segments": [{"line": {"length": 5.0}},
///                 {"arc": {"radius": 2.0, "angle_deg": 90}},
///                 {"bezier": {"controls": [[1, 0], [2, 1], [3, 1]]}}]}
///
/// "start" is optional (the origin, heading along +x); inside it both keys are optional. A
/// positive arc angle turns left. Bezier controls P1, P2, P3 are in the segment's start frame
/// (x forward, y left). Unknown keys are refused, so a misspelt key cannot be silently ignored.
#pragma once

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string_view>

#include "reference/io/file_error.hpp"
#include "reference/locomotion/path.hpp"

namespace locoid::io {

/// Reads a path file. Throws FileError naming the file and the JSON field
/// ("segments[1].arc.radius"), what was expected, what was found and a hint, for: a file that
/// cannot be read, invalid JSON (with its line and column), a missing or unknown key, a value of
/// the wrong type, and a value the path model refuses (see locoid::validate).
Path read_path_json(const std::filesystem::path& file);

/// The same from text in memory; `name` is used in error messages only.
Path parse_path_json(std::string_view text, const std::filesystem::path& name);

/// The path as the JSON object read_path_json reads (degrees, metres; always with "start").
nlohmann::json path_to_json(const Path& path);

}  // namespace locoid::io
