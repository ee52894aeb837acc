/// @file
/// Motion capture and the locomotion model: read_bvh (reference/io/bvh.hpp), and learn, walk and
/// eval, the code of `locoid learn`, `locoid walk` and `locoid eval` (cli/*_command.hpp) with
/// Python values in place of the files.

#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include "cli/eval_command.hpp"
#include "cli/learn_command.hpp"
#include "cli/walk_command.hpp"
#include "python/arrays.hpp"
#include "python/bindings.hpp"
#include "python/keywords.hpp"
#include "reference/io/bvh.hpp"
#include "reference/io/locomotion_model_file.hpp"
#include "reference/io/path_json.hpp"

namespace py = pybind11;

namespace locoid::python {
namespace {

struct WalkModel {
  LocomotionModel model;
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

/// "a,b,..." for `--orders` / `--block-rows` from an int, a list of ints or the string itself.
std::string integer_list(py::handle value, const char* what) {
  if (py::isinstance<py::str>(value)) return py::str(value);
  if (py::isinstance<py::int_>(value)) return py::str(value);
  std::string text;
  try {
    for (const py::handle v : py::iter(value))
      text += (text.empty() ? "" : ",") + std::to_string(v.cast<long long>());
  } catch (const py::cast_error&) {
    throw py::type_error(std::string("learn(): ") + what + ": expected an int or a list of ints");
  }
  return text;
}

WalkModel learn_files(const std::vector<std::string>& paths, const py::kwargs& kwargs) {
  cli::LearnArgs a;
  a.captures = paths;
  py::object orders = py::none(), block_rows = py::none();
  Keywords k(kwargs, "learn()");
  k.take("orders", orders);
  k.take("block_rows", block_rows);
  k.take("fps", a.fps);
  k.take("state_memory", a.state_memory_s);
  k.finish();
  if (!orders.is_none()) a.orders = integer_list(orders, "orders");
  if (!block_rows.is_none()) a.block_rows = integer_list(block_rows, "block_rows");
  WalkModel out;
  py::gil_scoped_release release;
  out.model = cli::learn_from_files(a);
  return out;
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
  cli::WalkArgs a;
  bool foot_lock = true;
  std::filesystem::path out;
  Keywords k(kwargs, "walk()");
  k.take("speed", a.speed);
  k.take("fps", a.fps);
  k.take("start_pose", a.start_pose);
  k.take("pelvis_from", a.pelvis_from);
  k.take("pelvis_window", a.pelvis_window);
  k.take("foot_lock", foot_lock);
  k.take("out", out);
  k.finish();
  a.no_foot_lock = !foot_lock;
  std::optional<Path> given;
  if (!path.is_none()) given = path_from_python(path);
  cli::WalkResult result;
  {
    py::gil_scoped_release release;
    result = cli::synthesize_walk(self.model, a, given);
    if (!out.empty()) io::write_bvh_file(out, self.model.skeleton, result.motion);
  }
  py::dict motion = motion_dict(self.model.skeleton, result.motion);
  motion["initial_states"] = result.initial;
  return motion;
}

py::object evaluate(const WalkModel& self,
                    const std::vector<std::string>& captures,
                    const py::kwargs& kwargs) {
  metrics::FootskateParams params;
  Keywords k(kwargs, "eval()");
  k.take("contact_height", params.contact_height_m);
  k.take("skate_speed", params.skate_speed_m_s);
  k.take("average_frames", params.moving_average_frames);
  k.finish();
  std::string text;
  {
    py::gil_scoped_release release;
    text = cli::evaluate_captures_json(self.model, captures, params).dump();
  }
  return py::module_::import("json").attr("loads")(text);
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
            without_gil([&] { io::write_locomotion_model(path, self.model); });
          },
          py::arg("path"))
      .def_property_readonly("frame_time_s",
                             [](const WalkModel& self) { return self.model.frame_time_s; })
      .def_property_readonly("mean_speed_m_s",
                             [](const WalkModel& self) { return self.model.mean_speed_m_s; })
      .def_property_readonly(
          "skeleton", [](const WalkModel& self) { return skeleton_dict(self.model.skeleton); });
  m.def("learn", &learn_files, py::arg("paths"));
  m.def(
      "load_walk_model",
      [](const std::string& path) {
        return WalkModel{without_gil([&] { return io::read_locomotion_model(path); })};
      },
      py::arg("path"));
  m.def("evaluate", &evaluate, py::arg("model"), py::arg("captures"));
}

}  // namespace locoid::python
