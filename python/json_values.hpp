/// @file
/// A result's JSON value (an app/ result's to_json(), what the command prints) as the Python
/// objects json.loads would give for the printed text: dicts, lists, str, int, float, bool, None;
/// a NaN or Inf number as None, as the printed text has it (null). No text in between.
#pragma once

#include <pybind11/pybind11.h>

#include <nlohmann/json.hpp>

namespace locoid::python {

pybind11::object to_python(const nlohmann::json& value);

}  // namespace locoid::python
