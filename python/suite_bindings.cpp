/// @file
/// suite_run: `locoid suite` (app::run_suite) with Python functions as in-process implementations
/// (suite/implementations/in_process.hpp). The suite runs with the GIL released; each call of a
/// function takes it back for the call only.

#include <pybind11/stl.h>

#include <memory>
#include <stdexcept>

#include "app/suite.hpp"
#include "python/bindings.hpp"
#include "python/objects.hpp"
#include "suite/implementations/in_process.hpp"

namespace py = pybind11;

namespace locoid::python {
namespace {

/// A Python object shared by the copies of an implementation, which the suite makes without the
/// GIL: copying the pointer touches no reference count; the last owner takes the GIL to drop it.
std::shared_ptr<py::object> shared_object(py::object object) {
  return {new py::object(std::move(object)), [](py::object* p) {
            py::gil_scoped_acquire gil;
            delete p;
          }};
}

/// "ValueError: the message" of the Python exception being handled.
std::string describe(const py::error_already_set& e) {
  return std::string(py::str(e.type().attr("__name__"))) + ": " + std::string(py::str(e.value()));
}

suite::ModelFunction python_function(const std::string& name, py::object function) {
  return [name, callable = shared_object(std::move(function))](
             std::span<const Experiment> experiments, Eigen::Index order, Eigen::Index block_rows) {
    py::gil_scoped_acquire gil;
    try {
      const py::object result =
          (*callable)(experiments_to_python(experiments),
                      order > 0 ? py::object(py::int_(order)) : py::object(py::none()),
                      py::int_(block_rows));
      return model_from_python(result, "returned").file;
    } catch (const py::error_already_set& e) {
      throw std::runtime_error("raised " + describe(e));
    }
  };
}

py::tuple suite_run(const py::dict& functions, const suite::SuiteOptions& base) {
  suite::SuiteOptions options = base;
  for (const auto& [name, function] : functions) {
    const std::string text = py::str(name);
    options.in_process.push_back(suite::in_process_implementation(
        text,
        python_function(text, py::reinterpret_borrow<py::object>(function)),
        options.impl_timeout));
  }
  app::SuiteRequest request{std::move(options)};
  app::SuiteResult result;
  {
    py::gil_scoped_release release;
    result = app::run_suite(request);
    request.options.in_process
        .clear();  // the functions' last owners, dropped where the GIL is taken
  }
  return py::make_tuple(result.status(), result.message);
}

}  // namespace

void bind_suite(py::module_& m) {
  m.def(
      "suite_run",
      [](const py::dict& functions,
         const std::vector<std::string>& commands,
         const std::string& cases,
         bool quick,
         const std::string& out,
         const std::vector<std::string>& judge,
         const std::string& baseline,
         double impl_timeout,
         const std::string& data,
         bool no_data,
         const std::string& keep_failed) {
        suite::SuiteOptions o;
        o.impls = commands;
        o.cases = cases;
        o.quick = quick;
        o.output = out;
        o.judge = judge;
        o.baseline = baseline;
        o.impl_timeout = impl_timeout;
        o.data = data;
        o.no_data = no_data;
        o.keep_failed = keep_failed;
        return suite_run(functions, o);
      },
      py::arg("functions"),
      py::arg("commands"),
      py::arg("cases"),
      py::arg("quick"),
      py::arg("out"),
      py::arg("judge"),
      py::arg("baseline"),
      py::arg("impl_timeout"),
      py::arg("data"),
      py::arg("no_data"),
      py::arg("keep_failed"),
      "Runs the suite; returns (verdict, message). locoid.suite.run is the documented entry.");
}

}  // namespace locoid::python
