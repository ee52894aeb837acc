/// @file
/// locoid.Dataset, read_dataset, write_dataset and synth_lti (app::run_synth_lti, what
/// `locoid synth lti` runs).

#include <pybind11/stl.h>

#include <limits>
#include <optional>

#include "app/option_values.hpp"
#include "app/synth.hpp"
#include "python/arrays.hpp"
#include "python/bindings.hpp"
#include "python/keywords.hpp"
#include "python/objects.hpp"

namespace py = pybind11;

namespace locoid::python {
namespace {

Dataset make_dataset(py::handle experiments, py::handle truth, py::handle x0, py::handle dt) {
  Dataset out;
  io::DatasetFile& d = out.file;
  d.experiments = experiments_from_python(experiments);
  if (!truth.is_none()) d.truth = model_from_python(truth, "truth").file.model;
  if (!x0.is_none()) {
    Eigen::Index j = 0;
    for (const py::object& v : sequence_items(x0, "x0", "one vector (or None) per experiment")) {
      const std::string who = "x0[" + std::to_string(j++) + "]";
      d.x0.push_back(v.is_none() ? std::nullopt
                                 : std::optional<Eigen::VectorXd>(vector_from_numpy(v, who)));
    }
  }
  if (!dt.is_none()) {
    if (py::isinstance<py::bool_>(dt) ||
        !py::isinstance(dt, py::module_::import("numbers").attr("Real")))
      throw py::type_error("Dataset(): dt: expected a number of seconds, got " +
                           std::string(py::str(py::type::of(dt).attr("__name__"))));
    d.dt = dt.cast<double>();
  }
  return out;
}

py::object truth_model(const Dataset& self) {
  if (!self.file.truth) return py::none();
  Model truth;
  truth.file.model = *self.file.truth;
  truth.file.implementation = "truth";
  for (const auto& x : self.file.x0)
    if (x) truth.file.x0.push_back(*x);
  if (truth.file.x0.size() != self.file.experiments.size()) truth.file.x0.clear();
  truth.file.attributes = self.file.truth_attributes;
  return py::cast(std::move(truth));
}

Dataset synth_lti(const py::kwargs& kwargs) {
  app::SynthLtiRequest r;  // no output: the dataset in memory
  bool no_feedthrough = false;
  std::string input = "white";
  Keywords k(kwargs, "synth.lti()");
  k.take("states", r.system.n);
  k.take("inputs", r.system.m);
  k.take("outputs", r.system.p);
  k.take("experiments", r.experiments.experiments);
  k.take("samples", r.experiments.samples_min);
  k.take("samples_max", r.experiments.samples_max);
  k.take("pole_radius", r.system.max_pole_radius);
  k.take("min_pole_radius", r.system.min_pole_radius);
  k.take("snr", r.experiments.snr_db);
  k.take("no_feedthrough", no_feedthrough);
  k.take("seed", r.seed);
  k.take("input", input);
  k.finish();
  r.system.feedthrough = !no_feedthrough;
  r.experiments.input = app::parse_input_kind(input);
  return Dataset{without_gil([&] { return app::run_synth_lti(r).dataset; })};
}

}  // namespace

void bind_data(py::module_& m) {
  py::class_<Dataset>(m, "Dataset", "Experiments (u, y), optional x0 per experiment, dt, truth")
      .def(py::init(&make_dataset),
           py::arg("experiments"),
           py::arg("truth") = py::none(),
           py::arg("x0") = py::none(),
           py::arg("dt") = py::none())
      .def_property_readonly(
          "experiments",
          [](py::object self) {
            py::list out;
            for (const Experiment& e : self.cast<Dataset&>().file.experiments)
              out.append(py::make_tuple(samples_view(e.u, self), samples_view(e.y, self)));
            return out;
          })
      .def_property_readonly("x0",
                             [](py::object self) {
                               py::list out;
                               for (const auto& x : self.cast<Dataset&>().file.x0)
                                 out.append(x ? py::object(vector_view(*x, self)) : py::none());
                               return out;
                             })
      .def_property_readonly("dt", [](const Dataset& self) { return self.file.dt; })
      .def_property_readonly("truth", &truth_model)
      .def("__len__", [](const Dataset& self) { return self.file.experiments.size(); })
      .def("__repr__", [](const Dataset& self) {
        const auto& e = self.file.experiments;
        return "<locoid.Dataset experiments=" + std::to_string(e.size()) +
               (e.empty() ? std::string()
                          : " m=" + std::to_string(e.front().u.rows()) +
                                " p=" + std::to_string(e.front().y.rows())) +
               (self.file.truth ? " truth" : "") + ">";
      });

  m.def(
      "read_dataset",
      [](const std::string& path) {
        return Dataset{without_gil([&] { return io::read_dataset(path); })};
      },
      py::arg("path"));
  m.def(
      "write_dataset",
      [](const std::string& path, const Dataset& dataset) {
        without_gil([&] { io::write_dataset(path, dataset.file); });
      },
      py::arg("path"),
      py::arg("dataset"));
  m.def("synth_lti", &synth_lti, "A random system and its experiments (locoid synth lti)");
}

}  // namespace locoid::python
