/// @file
/// locoid.Model, identify, load_model, score (app::run_identify and app::run_score, what
/// `locoid identify` and `locoid score` run).

#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include <utility>

#include "app/identify.hpp"
#include "app/option_values.hpp"
#include "app/score.hpp"
#include "python/arrays.hpp"
#include "python/bindings.hpp"
#include "python/json_values.hpp"
#include "python/keywords.hpp"
#include "python/objects.hpp"

namespace py = pybind11;

namespace locoid::python {
namespace {

/// An attribute value as a Python int, float or str.
py::object attribute_object(const io::AttributeValue& value) {
  return std::visit([](const auto& v) -> py::object { return py::cast(v); }, value);
}

std::string text_attribute(const io::Attributes& a, const char* name, const char* fallback) {
  const auto found = a.find(name);
  if (found == a.end()) return fallback;
  if (const auto* text = std::get_if<std::string>(&found->second)) return *text;
  return py::str(attribute_object(found->second));
}

/// obj.name, or obj[name] for a mapping; an unset py::object when neither.
py::object member(py::handle object, const char* name) {
  if (py::hasattr(object, name)) return object.attr(name);
  if (py::isinstance<py::dict>(object) || py::hasattr(object, "keys")) {
    if (object.attr("__contains__")(name).cast<bool>()) return object[name];
  }
  return {};
}

Model identify_experiments(py::handle experiments, const py::kwargs& kwargs) {
  app::IdentifyRequest r;  // no output: the model in memory
  IdentifyOptions& o = r.options;
  std::string order_rule = "noise-floor", bd = "ls", x0 = "ls", rfactor = "auto";
  std::string stability = "auto";
  bool no_feedthrough = false, remove_mean = false;
  Keywords k(kwargs, "identify()");
  k.take_count("order", "--order", o.order);
  k.take_count("block_rows", "--block-rows", o.block_rows);
  k.take("order_rule", order_rule);
  k.take("bd", bd);
  k.take("x0", x0);
  k.take("rfactor", rfactor);
  k.take("stability", stability);
  k.take("stability_margin", o.stability_margin);
  k.take("threads", o.threads);
  k.take("no_feedthrough", no_feedthrough);
  k.take("remove_mean", remove_mean);
  k.finish();
  o.order_rule = app::parse_order_rule(order_rule);
  o.bd = app::parse_bd_method(bd);
  o.x0 = app::parse_x0_method(x0);
  o.rfactor = app::parse_rfactor(rfactor);
  o.stability = app::parse_stability(stability);
  o.feedthrough = !no_feedthrough;
  o.remove_operating_point = remove_mean;
  app::check_identify_options(o);  // before the data, as the command
  r.dataset = experiments_from_python(experiments);
  return Model{without_gil([&] { return app::run_identify(r).model; })};
}

py::array simulate_model(const Model& self, py::handle u, py::handle x0) {
  const StateSpaceModel& model = self.file.model;
  const Eigen::MatrixXd inputs = samples_from_numpy(u, "simulate(): u", model.inputs());
  Eigen::VectorXd initial = Eigen::VectorXd::Zero(model.states());
  if (!x0.is_none()) initial = vector_from_numpy(x0, "simulate(): x0", model.states());
  Eigen::MatrixXd y;
  {
    py::gil_scoped_release release;
    y = simulate(model, inputs, initial);
  }
  return samples_copy(y);
}

py::dict stage_seconds(const Model& self) {
  py::dict out;
  const std::string prefix = "seconds_";
  for (const auto& [name, value] : self.file.attributes)
    if (name.rfind(prefix, 0) == 0)
      out[py::str(name.substr(prefix.size()))] = attribute_object(value);
  return out;
}

std::string model_repr(const Model& self) {
  const StateSpaceModel& m = self.file.model;
  return "<locoid.Model n=" + std::to_string(m.states()) + " m=" + std::to_string(m.inputs()) +
         " p=" + std::to_string(m.outputs()) +
         " status=" + text_attribute(self.file.attributes, "status", "success") + ">";
}

}  // namespace

std::vector<py::object> sequence_items(py::handle object,
                                       const std::string& what,
                                       const std::string& expected) {
  const auto fail = [&] {
    return py::value_error(what + ": expected " + expected + ", got " +
                           std::string(py::str(py::type::of(object).attr("__name__"))));
  };
  if (!py::isinstance<py::sequence>(object) || py::isinstance<py::str>(object)) throw fail();
  const Py_ssize_t length = PyObject_Length(object.ptr());  // -1 for a 0-d array
  if (length < 0) {
    PyErr_Clear();
    throw fail();
  }
  std::vector<py::object> items;
  for (Py_ssize_t k = 0; k < length; ++k) {
    items.push_back(py::reinterpret_steal<py::object>(PySequence_GetItem(object.ptr(), k)));
    if (!items.back()) throw py::error_already_set();
  }
  return items;
}

Model model_from_python(py::handle object, const std::string& who) {
  if (py::isinstance<Model>(object)) return object.cast<Model>();
  Model out;
  StateSpaceModel& m = out.file.model;
  const char* names[] = {"A", "B", "C", "D"};
  Eigen::MatrixXd* fields[] = {&m.A, &m.B, &m.C, &m.D};
  for (int k = 0; k < 4; ++k) {
    const py::object value = member(object, names[k]);
    if (!value)
      throw py::value_error(who +
                            ": expected a locoid.Model or an object with A, B, C, D (as "
                            "attributes or keys), got " +
                            std::string(py::str(py::type::of(object).attr("__name__"))) +
                            " without " + names[k]);
    *fields[k] = matrix_from_numpy(value, who + ": " + names[k]);
  }
  try {
    validate_model(m, who);
  } catch (const std::invalid_argument& e) {
    throw py::value_error(e.what());
  }
  if (const py::object x0 = member(object, "x0"); x0 && !x0.is_none()) {
    Eigen::Index j = 0;
    for (const py::object& v : sequence_items(x0, who + ": x0", "one vector per experiment"))
      out.file.x0.push_back(
          vector_from_numpy(v, who + ": x0[" + std::to_string(j++) + "]", m.states()));
  }
  if (const py::object sv = member(object, "singular_values"); sv && !sv.is_none())
    out.file.singular_values = vector_from_numpy(sv, who + ": singular_values");
  for (const char* name : {"status", "message"})
    if (const py::object text = member(object, name); text && !text.is_none())
      out.file.attributes[name] = std::string(py::str(text));
  out.file.implementation = "python";
  return out;
}

std::vector<Experiment> experiments_from_python(py::handle object) {
  if (py::isinstance<Dataset>(object)) return object.cast<const Dataset&>().file.experiments;
  const std::string expected = "a non-empty list of (u, y) pairs, u (N, m) or None, y (N, p)";
  const std::vector<py::object> list = sequence_items(object, "experiments", expected);
  if (list.empty()) throw py::value_error("experiments: expected " + expected + ", got []");
  std::vector<Experiment> out;
  for (std::size_t j = 0; j < list.size(); ++j) {
    const std::string who = "experiments[" + std::to_string(j) + "]";
    const std::vector<py::object> pair = sequence_items(list[j], who, "a (u, y) pair");
    if (pair.size() != 2)
      throw py::value_error(who + ": expected a (u, y) pair, got " + std::to_string(pair.size()) +
                            " items");
    Experiment e;
    e.y = samples_from_numpy(pair[1], who + " y");
    const py::object& u = pair[0];
    e.u = u.is_none() ? Eigen::MatrixXd(0, e.y.cols()) : samples_from_numpy(u, who + " u");
    if (e.u.cols() != e.y.cols())
      throw py::value_error(who + ": u has " + std::to_string(e.u.cols()) + " rows, y has " +
                            std::to_string(e.y.cols()) + " (expected one row per sample in both)");
    out.push_back(std::move(e));
  }
  return out;
}

py::list experiments_to_python(std::span<const Experiment> experiments) {
  py::list out;
  for (const Experiment& e : experiments)
    out.append(py::make_tuple(samples_copy(e.u), samples_copy(e.y)));
  return out;
}

void bind_models(py::module_& m) {
  py::class_<Model>(m, "Model", "A state-space model x+ = A x + B u, y = C x + D u")
      .def(py::init([](py::kwargs kwargs) { return model_from_python(kwargs, "Model()"); }),
           "Model(A=, B=, C=, D=, x0=None, singular_values=None, status=None, message=None)")
      .def_property_readonly(
          "A", [](py::object self) { return matrix_view(self.cast<Model&>().file.model.A, self); })
      .def_property_readonly(
          "B", [](py::object self) { return matrix_view(self.cast<Model&>().file.model.B, self); })
      .def_property_readonly(
          "C", [](py::object self) { return matrix_view(self.cast<Model&>().file.model.C, self); })
      .def_property_readonly(
          "D", [](py::object self) { return matrix_view(self.cast<Model&>().file.model.D, self); })
      .def_property_readonly("x0",
                             [](py::object self) {
                               py::list out;
                               for (const auto& x : self.cast<Model&>().file.x0)
                                 out.append(vector_view(x, self));
                               return out;
                             })
      .def_property_readonly("singular_values",
                             [](py::object self) {
                               return vector_view(self.cast<Model&>().file.singular_values, self);
                             })
      .def_property_readonly("order", [](const Model& self) { return self.file.model.states(); })
      .def_property_readonly("status",
                             [](const Model& self) {
                               return text_attribute(self.file.attributes, "status", "success");
                             })
      .def_property_readonly(
          "message",
          [](const Model& self) { return text_attribute(self.file.attributes, "message", ""); })
      .def_property_readonly("stage_seconds", &stage_seconds)
      .def_property_readonly("seconds", [](const Model& self) { return self.file.seconds; })
      .def_property_readonly("implementation",
                             [](const Model& self) { return self.file.implementation; })
      .def_property_readonly("attributes",
                             [](const Model& self) {
                               py::dict out;
                               for (const auto& [name, value] : self.file.attributes)
                                 out[py::str(name)] = attribute_object(value);
                               return out;
                             })
      .def("simulate",
           &simulate_model,
           py::arg("u"),
           py::arg("x0") = py::none(),
           "y (N, p) from u (N, m) and x0 (n,), zero by default")
      .def(
          "save",
          [](const Model& self, const std::filesystem::path& path) {
            without_gil([&] { io::write_model(path, self.file); });
          },
          py::arg("path"),
          "Writes the model file (atomically)")
      .def("__repr__", &model_repr);

  m.def("identify",
        &identify_experiments,
        py::arg("experiments"),
        "identify(experiments, order=None, block_rows=None, **options) -> Model");
  m.def(
      "load_model",
      [](const std::string& path) {
        return Model{without_gil([&] { return io::read_model(path); })};
      },
      py::arg("path"));
  m.def(
      "score",
      [](py::handle model,
         py::handle dataset,
         const std::string& model_name,
         const std::string& dataset_name) {
        app::ScoreRequest r;  // both in memory
        r.model = model_from_python(model, "score(): model").file;
        io::DatasetFile data;
        if (py::isinstance<Dataset>(dataset))
          data = dataset.cast<const Dataset&>().file;
        else
          data.experiments = experiments_from_python(dataset);
        r.dataset = std::move(data);
        r.model_name = model_name;
        r.dataset_name = dataset_name;
        return to_python(without_gil([&] { return app::run_score(r); }).to_json());
      },
      py::arg("model"),
      py::arg("dataset"),
      py::arg("model_name") = "model",
      py::arg("dataset_name") = "dataset");
}

}  // namespace locoid::python
