/// @file
/// The two objects the package passes around, each the C++ file struct it mirrors.
/// locoid.Model: a model as a model file holds it (io::ModelFile: A, B, C, D, one x0 per
/// experiment, singular values, operating point, the /model attributes such as status and
/// message), whether identify made it, load_model read it or Python code gave it.
#pragma once

#include <pybind11/pybind11.h>

#include <span>
#include <string>
#include <vector>

#include "reference/ident/state_space.hpp"
#include "reference/io/hdf5_files.hpp"

namespace locoid::python {

struct Model {
  io::ModelFile file;
};

/// locoid.Dataset: experiments, optional x0 per experiment, dt, /truth and its attributes.
struct Dataset {
  io::DatasetFile file;
};

/// A locoid.Model as is, or any object with A, B, C, D as attributes or keys and optionally x0
/// (one vector per experiment, or None), singular_values, status and message. Shapes are checked
/// against each other (B n x m, C p x n, D p x m); ValueError "<who>: ..." otherwise.
Model model_from_python(pybind11::handle object, const std::string& who);

/// The items of a list, tuple or other sequence (not a string, not a 0-d array); ValueError
/// "<what>: expected <expected>, got <type>" for anything else.
std::vector<pybind11::object> sequence_items(pybind11::handle object,
                                             const std::string& what,
                                             const std::string& expected);

/// The experiments of a list of (u, y) pairs, u (N, m) or None for m = 0, y (N, p); a
/// locoid.Dataset gives its own. ValueError on anything else (which entry, expected, got).
std::vector<Experiment> experiments_from_python(pybind11::handle object);

/// The experiments as a list of (u, y) pairs of fresh arrays (N, m) and (N, p).
pybind11::list experiments_to_python(std::span<const Experiment> experiments);

}  // namespace locoid::python
