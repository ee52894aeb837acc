/// @file
/// The parts of the extension locoid._locoid, one function per file, each adding its names to
/// the module (module.cpp calls them in order).
#pragma once

#include <pybind11/pybind11.h>

namespace locoid::python {

/// `function()` with the GIL released: file reads and writes and the long computations, so that
/// other Python threads run meanwhile.
template <class F>
auto without_gil(F&& function) {
  pybind11::gil_scoped_release release;
  return function();
}

void bind_errors(pybind11::module_& m);  ///< errors.cpp: C++ exceptions -> locoid.errors
void bind_models(pybind11::module_& m);  ///< model_bindings.cpp: Model, identify, load_model, score
void bind_data(pybind11::module_& m);    ///< data_bindings.cpp: Dataset, files, synth_lti
void bind_suite(pybind11::module_& m);   ///< suite_bindings.cpp: suite_run with Python functions
void bind_motion(pybind11::module_& m);  ///< motion_bindings.cpp: BVH, learn, walk, eval

}  // namespace locoid::python
