#include "reference/io/locomotion_model_file.hpp"

#include <sstream>
#include <stdexcept>
#include <string>

#include "reference/io/hdf5_detail.hpp"
#include "reference/locomotion/training_feet.hpp"

namespace locoid::io {
namespace {

namespace fs = std::filesystem;
using detail::Hdf5Node;
using detail::index_name;

constexpr const char* kFormat = "locoid-locomotion-model";
constexpr std::int64_t kModelFileVersion = 1;
constexpr const char* kPelvisChain = "pelvis";

std::string channel_text(const Joint& joint) {
  std::string text;
  for (Channel c : joint.channels) {
    if (!text.empty()) text += ' ';
    text += to_string(c);
  }
  return text;
}

// The chain a joint belongs to, as stored in its "chain" attribute ("" for none).
std::string chain_of(const ChainAssignment& chains, int joint) {
  if (joint == chains.pelvis) return kPelvisChain;
  for (Chain c : kAllChains)
    for (int j : chains.chain(c))
      if (j == joint) return std::string(to_string(c));
  return "";
}

std::int64_t required_integer(const Hdf5Node& node, const std::string& name) {
  const std::optional<AttributeValue> v = detail::read_attribute(node, name);
  if (!v || !std::holds_alternative<std::int64_t>(*v))
    detail::fail(node,
                 node.attribute_where(name),
                 v ? "expected an integer, found another type" : "missing; expected an integer");
  return std::get<std::int64_t>(*v);
}

double required_number(const Hdf5Node& node, const std::string& name) {
  const std::optional<double> v = detail::read_number_attribute(node, name);
  if (!v) detail::fail(node, node.attribute_where(name), "missing; expected a number");
  return *v;
}

// /tuning: one number attribute per tuning value, by its name (tuning_fields).
void write_tuning(const Hdf5Node& root, LocomotionTuning tuning) {
  const Hdf5Node g = detail::create_group(root, "tuning");
  for (const TuningField& f : tuning_fields())
    detail::write_attribute(g, std::string(f.name), f.value(tuning));
}

// A file without /tuning (written before it) was made with the defaults; a file that lacks a
// value (written before that value existed) has its default.
LocomotionTuning read_tuning(const Hdf5Node& root) {
  LocomotionTuning tuning;
  const std::optional<Hdf5Node> g = detail::open_optional_group(root, "tuning");
  if (!g) return tuning;
  for (const TuningField& f : tuning_fields())
    if (const std::optional<AttributeValue> v = detail::read_attribute(*g, std::string(f.name)))
      f.value(tuning) = required_number(*g, std::string(f.name));
  return tuning;
}

void write_sub_model(const Hdf5Node& root, SubModelId id, const SubModel& s) {
  const Hdf5Node g = detail::create_group(root, to_string(id));
  detail::write_matrix(g, "A", s.model.A);
  detail::write_matrix(g, "B", s.model.B);
  detail::write_matrix(g, "C", s.model.C);
  detail::write_matrix(g, "D", s.model.D);
  const Hdf5Node x0 = detail::create_group(g, "x0");
  for (std::size_t j = 0; j < s.x0.size(); ++j) detail::write_vector(x0, index_name(j), s.x0[j]);
  detail::write_vector(g, "singular_values", s.singular_values);
  const Hdf5Node op = detail::create_group(g, "operating_point");
  detail::write_vector(op, "u_mean", s.operating_point.u_mean);
  detail::write_vector(op, "y_mean", s.operating_point.y_mean);
  detail::write_attribute(g, "block_rows", static_cast<std::int64_t>(s.block_rows));
  detail::write_attribute(g, "order", static_cast<std::int64_t>(s.model.states()));
  detail::write_attribute(g, "principal_outputs", static_cast<std::int64_t>(s.principal_outputs));
  detail::write_attribute(g, "status", s.status);
  detail::write_attribute(g, "message", s.message);
}

SubModel read_sub_model(const Hdf5Node& root, SubModelId id) {
  const Hdf5Node g = detail::open_group(
      root, to_string(id), "a locomotion model holds /preprocessing, /ps, /s1 ... /s5");
  SubModel s;
  s.model.A = detail::read_matrix(g, "A", "(n, n)");
  s.model.B = detail::read_matrix(g, "B", "(n, m)");
  s.model.C = detail::read_matrix(g, "C", "(p, n)");
  s.model.D = detail::read_matrix(g, "D", "(p, m)");
  const Hdf5Node x0 = detail::open_group(g, "x0", "one initial state per training trial");
  for (const std::string& name : detail::indexed_members(x0, "trial"))
    s.x0.push_back(detail::read_vector(x0, name, "(n,)"));
  s.singular_values = detail::read_vector(g, "singular_values", "(k,)");
  const Hdf5Node op = detail::open_group(g, "operating_point", "u_mean (m,) and y_mean (p,)");
  s.operating_point.u_mean = detail::read_vector(op, "u_mean", "(m,)");
  s.operating_point.y_mean = detail::read_vector(op, "y_mean", "(p,)");
  s.block_rows = static_cast<Eigen::Index>(required_integer(g, "block_rows"));
  // Optional: a file written before principal outputs was identified on every output.
  if (detail::read_attribute(g, "principal_outputs"))
    s.principal_outputs = static_cast<Eigen::Index>(required_integer(g, "principal_outputs"));
  s.status =
      detail::read_string_attribute(g, "status", "the identification status, e.g. 'success'");
  s.message = detail::read_string_attribute(g, "message", "may be empty");
  return s;
}

Joint read_joint(const Hdf5Node& joints, const std::string& name, std::string& chain) {
  const Hdf5Node g = detail::open_group(joints, name);
  Joint joint;
  joint.name = detail::read_string_attribute(g, "name", "the joint's BVH name");
  joint.parent = static_cast<int>(required_integer(g, "parent"));
  std::istringstream channels(
      detail::read_string_attribute(g, "channels", "e.g. 'Zrotation Xrotation Yrotation'"));
  for (std::string word; channels >> word;) {
    const std::optional<Channel> c = parse_channel(word);
    if (!c)
      detail::fail(g,
                   g.attribute_where("channels"),
                   "expected BVH channel names, found '" + word + "'",
                   "Xposition Yposition Zposition Xrotation Yrotation Zrotation");
    joint.channels.push_back(*c);
  }
  chain = detail::read_string_attribute(g, "chain", "pelvis, right_leg, ..., or empty");
  const Eigen::VectorXd offset = detail::read_vector(g, "offset", "(3,)");
  if (offset.size() != 3)
    detail::fail(g,
                 g.child_path("offset"),
                 "expected shape (3,), found (" + std::to_string(offset.size()) + ",)");
  joint.offset = offset;
  if (detail::has_member(g, "end_site")) {
    const Eigen::VectorXd end = detail::read_vector(g, "end_site", "(3,)");
    if (end.size() != 3)
      detail::fail(g,
                   g.child_path("end_site"),
                   "expected shape (3,), found (" + std::to_string(end.size()) + ",)");
    joint.end_site = Eigen::Vector3d(end);
  }
  return joint;
}

}  // namespace

void write_locomotion_model(const fs::path& file, const LocomotionModel& m) {
  try {
    validate_locomotion_model(m);
  } catch (const std::invalid_argument& e) {
    throw FileError(file, "(not written)", e.what());
  }
  detail::write_atomically(file, [&m](const Hdf5Node& root) {
    detail::write_attribute(root, "format", std::string(kFormat));
    detail::write_attribute(root, "version", kModelFileVersion);
    detail::write_attribute(root, "frame_time_s", m.frame_time_s);
    detail::write_attribute(root, "meters_per_unit", m.meters_per_unit);
    detail::write_attribute(root, "unit", m.unit);
    detail::write_attribute(root, "naming", m.chains.naming);
    detail::write_attribute(root, "step_frequency_hz", m.step_frequency_hz);
    detail::write_attribute(root, "cutoff_hz", m.cutoff_hz);
    detail::write_attribute(root, "pelvis_height_m", m.pelvis_height_m);
    detail::write_attribute(root, "mean_speed_m_s", m.mean_speed_m_s);
    detail::write_attribute(root, "lower_neck", static_cast<std::int64_t>(m.lower_neck));
    detail::write_attribute(root, "floor_m", m.floor_m);
    detail::write_attribute(root, "stance_height_m", m.stance_height_m);
    write_tuning(root, m.tuning);
    const Hdf5Node joints = detail::create_group(detail::create_group(root, "skeleton"), "joints");
    for (int j = 0; j < m.skeleton.size(); ++j) {
      const Joint& joint = m.skeleton.joint(j);
      const Hdf5Node g = detail::create_group(joints, index_name(static_cast<std::size_t>(j)));
      detail::write_attribute(g, "name", joint.name);
      detail::write_attribute(g, "parent", static_cast<std::int64_t>(joint.parent));
      detail::write_attribute(g, "channels", channel_text(joint));
      detail::write_attribute(g, "chain", chain_of(m.chains, j));
      detail::write_vector(g, "offset", joint.offset);
      if (joint.end_site) detail::write_vector(g, "end_site", *joint.end_site);
    }
    detail::write_vector(root, "template_frame", m.template_frame);
    detail::write_matrix(root, "turn_gain", m.turn_gain);
    detail::write_vector(root, "turn_input_limit", m.turn_input_limit);
    detail::write_vector(root, "turn_response_limit", m.turn_response_limit);
    detail::write_vector(root, "swing_height_m", m.swing_height_m);
    for (std::size_t k = 0; k < kSubModelCount; ++k)
      write_sub_model(root, static_cast<SubModelId>(k), m.models[k]);
    const Hdf5Node training = detail::create_group(root, "training");
    for (std::size_t j = 0; j < m.trials.size(); ++j) {
      const TrainingTrial& t = m.trials[j];
      const Hdf5Node g = detail::create_group(training, index_name(j));
      detail::write_attribute(g, "name", t.name);
      detail::write_attribute(g, "speed_m_s", t.speed_m_s);
      detail::write_attribute(g, "first_frame", static_cast<double>(t.first_frame));
      detail::write_attribute(g, "capture_frames", static_cast<double>(t.capture_frames));
      detail::write_samples(g, "zigzag_local", t.zigzag_local);
      detail::write_samples(g, "pelvis_rotation", t.pelvis_rotation);
      for (Chain c : kAllChains) detail::write_samples(g, std::string(to_string(c)), t.chains[c]);
    }
  });
}

LocomotionModel read_locomotion_model(const fs::path& file) {
  const Hdf5Node root = detail::open_file_for_reading(file, "a locoid locomotion model file");
  detail::check_format(root, kFormat, kModelFileVersion);
  LocomotionModel m;
  m.frame_time_s = required_number(root, "frame_time_s");
  m.meters_per_unit = required_number(root, "meters_per_unit");
  m.unit =
      detail::read_string_attribute(root, "unit", "the length unit of the skeleton, e.g. 'cm'");
  m.chains.naming = detail::read_string_attribute(root, "naming", "the skeleton's naming style");
  m.step_frequency_hz = required_number(root, "step_frequency_hz");
  m.cutoff_hz = required_number(root, "cutoff_hz");
  m.pelvis_height_m = required_number(root, "pelvis_height_m");
  m.mean_speed_m_s = required_number(root, "mean_speed_m_s");
  m.lower_neck = static_cast<int>(required_integer(root, "lower_neck"));
  {
    const Hdf5Node skeleton =
        detail::open_group(root, "skeleton", "the skeleton's joints are /skeleton/joints/000 ...");
    const Hdf5Node joints = detail::open_group(skeleton, "joints");
    for (const std::string& name : detail::indexed_members(joints, "joint")) {
      std::string chain;
      Joint joint = read_joint(joints, name, chain);
      int index = -1;
      try {
        index = m.skeleton.add_joint(std::move(joint));
      } catch (const std::invalid_argument& e) {
        detail::fail(joints, joints.child_path(name), e.what());
      }
      if (chain == kPelvisChain) {
        m.chains.pelvis = index;
        continue;
      }
      bool known = chain.empty();
      for (Chain c : kAllChains)
        if (chain == to_string(c)) {
          m.chains.chains[static_cast<std::size_t>(c)].push_back(index);
          known = true;
        }
      if (!known)
        detail::fail(
            joints,
            joints.child_path(name) + " attribute \"chain\"",
            "expected pelvis, right_leg, left_leg, spine, right_arm, left_arm or empty, found '" +
                chain + "'");
    }
  }
  m.template_frame = detail::read_vector(root, "template_frame", "(channels,)");
  m.tuning = read_tuning(root);
  // Optional: files written before the turn response walk curves as PS alone does (zero).
  if (detail::has_member(root, "turn_gain")) {
    const Eigen::MatrixXd g = detail::read_matrix(root, "turn_gain", "(3, 2)");
    if (g.rows() != 3 || g.cols() != 2)
      detail::fail(root,
                   "/turn_gain",
                   "expected shape (3, 2), found (" + std::to_string(g.rows()) + ", " +
                       std::to_string(g.cols()) + ")",
                   "PS's feedthrough from the heading rate and the centripetal acceleration");
    m.turn_gain = g;
  }
  // Optional: files written before the limit feed G the turn inputs unclamped (Inf).
  if (detail::has_member(root, "turn_input_limit")) {
    const Eigen::VectorXd limit = detail::read_vector(root, "turn_input_limit", "(2,)");
    if (limit.size() != 2)
      detail::fail(root,
                   "/turn_input_limit",
                   "expected shape (2,), found (" + std::to_string(limit.size()) + ",)",
                   "the training's largest |heading rate| (rad/s) and |centripetal acceleration| "
                   "(m/s^2)");
    m.turn_input_limit = limit;
  }
  // Optional: files written before it leave G's response unclamped (Inf).
  if (detail::has_member(root, "turn_response_limit")) {
    const Eigen::VectorXd limit = detail::read_vector(root, "turn_response_limit", "(3,)");
    if (limit.size() != 3)
      detail::fail(root,
                   "/turn_response_limit",
                   "expected shape (3,), found (" + std::to_string(limit.size()) + ",)",
                   "the training's largest turn response of the pelvis pitch, yaw and roll (rad)");
    m.turn_response_limit = limit;
  }
  // Optional: files written before it get the profile their learn would have stored (below).
  const bool has_swing = detail::has_member(root, "swing_height_m");
  if (has_swing) m.swing_height_m = detail::read_vector(root, "swing_height_m", "(16,)");
  for (std::size_t k = 0; k < kSubModelCount; ++k)
    m.models[k] = read_sub_model(root, static_cast<SubModelId>(k));
  {
    const Hdf5Node training =
        detail::open_group(root, "training", "one group per training capture");
    for (const std::string& name : detail::indexed_members(training, "trial")) {
      const Hdf5Node g = detail::open_group(training, name);
      TrainingTrial t;
      t.name = detail::read_string_attribute(g, "name", "the capture's file name");
      t.speed_m_s = required_number(g, "speed_m_s");
      t.zigzag_local = detail::read_samples(g, "zigzag_local", "(N, 3)");
      t.pelvis_rotation = detail::read_samples(g, "pelvis_rotation", "(N, 3)");
      if (t.zigzag_local.rows() != 3 || t.pelvis_rotation.rows() != 3)
        detail::fail(g, g.path, "expected zigzag_local and pelvis_rotation of shape (N, 3)");
      for (Chain c : kAllChains)
        t.chains[c] = detail::read_samples(g, std::string(to_string(c)), "(N, 3 joints)");
      // Optional: a file written before the walking part was cut learned from whole captures.
      const std::optional<double> first = detail::read_number_attribute(g, "first_frame");
      const std::optional<double> whole = detail::read_number_attribute(g, "capture_frames");
      t.first_frame = first ? static_cast<int>(*first) : 0;
      t.capture_frames = whole ? static_cast<int>(*whole) : static_cast<int>(t.frames());
      m.trials.push_back(std::move(t));
    }
  }
  // A file written before the floor or the swing was stored: what its learn would have stored.
  const std::optional<double> floor = detail::read_number_attribute(root, "floor_m");
  const std::optional<double> stance = detail::read_number_attribute(root, "stance_height_m");
  try {
    if (floor) m.floor_m = *floor;
    if (stance) m.stance_height_m = *stance;
    validate_locomotion_model(m);
    if (!floor) m.floor_m = training_floor_m(m);  // on a model known to be consistent
    if (!stance || !has_swing) {
      const TrainingFeet feet = training_feet(m);
      if (!stance) m.stance_height_m = feet.stance_height_m;
      if (!has_swing) m.swing_height_m = feet.swing_height_m;
    }
  } catch (const std::invalid_argument& e) {
    throw FileError(file, "contents", e.what(), "the file does not describe one consistent model");
  }
  return m;
}

}  // namespace locoid::io
