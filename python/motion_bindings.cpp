/// @file
/// Motion capture and the locomotion model: read_bvh (reference/io/bvh.hpp), and learn, walk and
/// eval (app::run_learn, app::run_walk, app::run_eval: what `locoid learn`, `locoid walk` and
/// `locoid eval` run) with Python values in place of the files.

#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include <memory>

#include "app/eval.hpp"
#include "app/learn.hpp"
#include "app/option_values.hpp"
#include "app/walk.hpp"
#include "python/arrays.hpp"
#include "python/bindings.hpp"
#include "python/json_values.hpp"
#include "python/keywords.hpp"
#include "reference/io/bvh.hpp"
#include "reference/io/locomotion_model_file.hpp"
#include "reference/io/path_json.hpp"

namespace py = pybind11;

namespace locoid::python {
namespace {

/// locoid.WalkModel: shared with the requests that walk it, never copied.
struct WalkModel {
  std::shared_ptr<const LocomotionModel> model;
};

/// {"names", "parents", "offsets" (J, 3), "channels" (per joint, BVH spellings), "end_sites"}.
py::dict skeleton_dict(const Skeleton& skeleton) {
  py::list names, parents, channels, end_sites;
  Eigen::MatrixXd offsets(skeleton.size(), 3);
  for (int j = 0; j < skeleton.size(); ++j) {
    const Joint& joint = skeleton.joint(j);
    names.append(joint.name);
    parents.append(joint.parent);
    offsets.row(j) = joint.offset.transpose();
    py::list c;
    for (Channel channel : joint.channels) c.append(std::string(to_string(channel)));
    channels.append(c);
    end_sites.append(joint.end_site
                         ? py::object(py::make_tuple(
                               joint.end_site->x(), joint.end_site->y(), joint.end_site->z()))
                         : py::object(py::none()));
  }
  py::dict out;
  out["names"] = names;
  out["parents"] = parents;
  out["offsets"] = matrix_copy(offsets);
  out["channels"] = channels;
  out["end_sites"] = end_sites;
  return out;
}

/// {"skeleton", "channels" ("Joint.Xrotation", ...), "frames" (F, channels), "frame_time_s"}.
py::dict motion_dict(const Skeleton& skeleton, const Motion& motion) {
  py::list channel_names;
  for (const Joint& joint : skeleton.joints())
    for (Channel channel : joint.channels)
      channel_names.append(joint.name + "." + std::string(to_string(channel)));
  py::dict out;
  out["skeleton"] = skeleton_dict(skeleton);
  out["channels"] = channel_names;
  out["frames"] = matrix_copy(motion.values);
  out["frame_time_s"] = motion.frame_time_s;
  return out;
}

py::dict read_bvh_file(const std::string& path) {
  io::BvhFile file;
  {
    py::gil_scoped_release release;
    file = io::read_bvh(path);
  }
  return motion_dict(file.skeleton, file.motion);
}

/// `--orders` / `--block-rows` from an int (one for all), a list of ints or the flag's text.
std::array<Eigen::Index, kSubModelCount> sub_model_values(py::handle value,
                                                          const char* what,
                                                          const std::string& option,
                                                          Eigen::Index min_value) {
  if (py::isinstance<py::str>(value))
    return app::parse_sub_model_values(py::str(value), option, min_value);
  std::vector<long long> values;
  try {
    if (py::isinstance<py::int_>(value))
      values.push_back(value.cast<long long>());
    else
      for (const py::handle v : py::iter(value)) values.push_back(v.cast<long long>());
  } catch (const py::cast_error&) {
    throw py::type_error(std::string("learn(): ") + what + ": expected an int or a list of ints");
  }
  return app::sub_model_values(values, option, min_value);
}

WalkModel learn_files(const std::vector<std::string>& paths, const py::kwargs& kwargs) {
  app::LearnRequest r;  // no output: the model in memory
  r.captures = paths;
  py::object orders = py::none(), block_rows = py::none();
  double fps = 30;  // the flag's default: kModelFrameTimeS
  Keywords k(kwargs, "learn()");
  k.take("orders", orders);
  k.take("block_rows", block_rows);
  k.take("fps", fps);
  k.take("state_memory", r.options.tuning.gait.state_memory_s);
  k.finish();
  if (!orders.is_none()) r.options.orders = sub_model_values(orders, "orders", "--orders", 1);
  if (!block_rows.is_none())
    r.options.block_rows = sub_model_values(block_rows, "block_rows", "--block-rows", 0);
  r.options.frame_time_s = app::frame_time_of_rate(fps, "--fps");
  app::LearnResult result = without_gil([&] { return app::run_learn(r); });
  // What `locoid learn` prints as "locoid: warning: ...", as Python warnings (UserWarning).
  for (const std::string& w : result.warnings)
    if (PyErr_WarnEx(PyExc_UserWarning, w.c_str(), 1) != 0) throw py::error_already_set();
  return WalkModel{std::make_shared<const LocomotionModel>(std::move(result.model))};
}

/// A path given as a dict (the path file's JSON object), JSON text, or a file name.
Path path_from_python(py::handle path) {
  if (py::isinstance<py::dict>(path)) {
    const std::string text = py::str(py::module_::import("json").attr("dumps")(path));
    return io::parse_path_json(text, "<path dict>");
  }
  const std::string text = py::str(py::module_::import("os").attr("fspath")(path));
  if (text.find('{') != std::string::npos) return io::parse_path_json(text, "<path JSON>");
  return io::read_path_json(text);
}

py::dict walk(const WalkModel& self, py::handle path, const py::kwargs& kwargs) {
  app::WalkRequest r;
  r.model = self.model;
  std::filesystem::path out;
  Keywords k(kwargs, "walk()");
  k.take("speed", r.synthesis.speed_m_s);
  k.take("fps", r.fps);
  k.take("start_pose", r.start_pose);
  k.take("pelvis_from", r.pelvis_from);
  k.take("pelvis_window", r.pelvis_window);
  k.take("foot_lock", r.synthesis.foot_lock);
  k.take("out", out);
  k.finish();
  r.output = out.string();
  if (!path.is_none()) r.path = path_from_python(path);
  const app::WalkResult result = without_gil([&] { return app::run_walk(r); });
  py::dict motion = motion_dict(self.model->skeleton, result.motion);
  motion["initial_states"] = result.initial;
  return motion;
}

py::object evaluate(const WalkModel& self,
                    const std::vector<std::string>& captures,
                    const py::kwargs& kwargs) {
  app::EvalRequest r;
  r.model = self.model;
  r.captures = captures;
  Keywords k(kwargs, "eval()");
  k.take("contact_height", r.params.contact_height_m);
  k.take("skate_speed", r.params.skate_speed_m_s);
  k.take("average_frames", r.params.moving_average_frames);
  k.finish();
  return to_python(without_gil([&] { return app::run_eval(r); }).to_json());
}

}  // namespace

void bind_motion(py::module_& m) {
  m.def("read_bvh",
        &read_bvh_file,
        py::arg("path"),
        "{'skeleton', 'channels' ('Joint.Xrotation', ...), 'frames' (F, channels), "
        "'frame_time_s'}");
  py::class_<WalkModel>(m, "WalkModel", "The locomotion model (locoid learn): PS, S1..S5, zig-zags")
      .def("walk",
           &walk,
           py::arg("path") = py::none(),
           "Walks `path` (a dict, JSON text or a path file), or pelvis_from=capture.bvh")
      .def(
          "save",
          [](const WalkModel& self, const std::filesystem::path& path) {
            without_gil([&] { io::write_locomotion_model(path, *self.model); });
          },
          py::arg("path"))
      .def_property_readonly("frame_time_s",
                             [](const WalkModel& self) { return self.model->frame_time_s; })
      .def_property_readonly("mean_speed_m_s",
                             [](const WalkModel& self) { return self.model->mean_speed_m_s; })
      .def_property_readonly(
          "skeleton", [](const WalkModel& self) { return skeleton_dict(self.model->skeleton); });
  m.def("learn", &learn_files, py::arg("paths"));
  m.def(
      "load_walk_model",
      [](const std::string& path) {
        return WalkModel{without_gil([&] {
          return std::make_shared<const LocomotionModel>(io::read_locomotion_model(path));
        })};
      },
      py::arg("path"));
  m.def("evaluate", &evaluate, py::arg("model"), py::arg("captures"));
}

}  // namespace locoid::python
