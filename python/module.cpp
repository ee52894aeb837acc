/// @file
/// The extension module locoid._locoid. The package locoid (python/locoid/__init__.py) re-exports
/// its names with their Python-side conveniences; docs/python.md is the user's guide.

#include <pybind11/pybind11.h>

#include "python/bindings.hpp"

PYBIND11_MODULE(_locoid, m) {
  m.doc() = "locoid's C++ core: PO-MOESP identification, files, scores, suite, locomotion";
  locoid::python::bind_errors(m);
  locoid::python::bind_models(m);
  locoid::python::bind_data(m);
  locoid::python::bind_suite(m);
  locoid::python::bind_motion(m);
}
