#include "cli/bvh_command.hpp"

#include <iomanip>
#include <iostream>
#include <memory>
#include <stdexcept>
#include <string>

#include "app/bvh.hpp"

namespace locoid::cli {

namespace {

/// `bvh convert`'s flags: the request's fields, and the order as spelled.
struct ConvertFlags {
  app::BvhConvertRequest request;
  std::string order;
};

std::string joint_list(const Skeleton& s,
                       const std::vector<int>& joints,
                       const std::string& naming) {
  std::string r;
  for (int j : joints) {
    if (!r.empty()) r += ", ";
    r += s.joint(j).name;
    const auto role = canonical_role(naming, s.joint(j).name);
    if (role && !role->empty() && *role != s.joint(j).name) r += " (" + *role + ")";
  }
  return r;
}

void run_info(const app::BvhInfoRequest& request) {
  const app::BvhInfoResult info = app::run_bvh_info(request);
  const io::BvhFile& f = info.bvh;
  const Skeleton& s = f.skeleton;
  const ChainAssignment& ch = info.chains;
  const UnitsEstimate& u = info.units;
  const double scale = request.read.scale;
  std::ostream& out = std::cout;
  out << "file: " << request.file << "\n";
  out << "joints: " << s.size() << " (" << s.channel_count() << " channels)\n";
  for (int j = 0; j < s.size(); ++j) {
    const Joint& joint = s.joint(j);
    out << "  " << std::setw(3) << j << "  " << joint.name;
    out << "  parent " << (joint.parent < 0 ? std::string("-") : s.joint(joint.parent).name);
    out << "  channels " << joint.channels.size();
    if (!joint.channels.empty()) {
      out << " [";
      for (std::size_t i = 0; i < joint.channels.size(); ++i)
        out << (i ? " " : "") << to_string(joint.channels[i]);
      out << "]";
    }
    if (const auto order = rotation_order(joint)) out << "  order " << to_string(*order);
    if (joint.end_site) out << "  end site";
    out << "\n";
  }
  out << "frames: " << f.motion.frames() << "\n";
  out << "frame time: " << f.motion.frame_time_s << " s (" << std::setprecision(4)
      << 1.0 / f.motion.frame_time_s << " fps), duration "
      << std::max(0, f.motion.frames() - 1) * f.motion.frame_time_s << " s\n"
      << std::setprecision(6);
  out << "units: hip height " << u.hip_height << " file units; estimated unit " << u.unit;
  if (u.meters_per_unit > 0)
    out << " (" << u.meters_per_unit << " m), hip height " << std::setprecision(3)
        << u.hip_height * u.meters_per_unit << " m" << std::setprecision(6);
  out << (scale != 1.0 ? " (after --scale " + std::to_string(scale) + ")" : std::string()) << "\n";
  out << "naming: " << ch.naming << "\n";
  out << "pelvis: " << s.joint(ch.pelvis).name << "\n";
  out << "chains:\n";
  for (Chain c : kAllChains)
    out << "  " << static_cast<int>(c) + 1 << " " << to_string(c) << " (" << ch.chain(c).size()
        << "): " << joint_list(s, ch.chain(c), ch.naming) << "\n";
  out << "dropped: " << ch.dropped.size() << "\n";
  for (const DroppedJoint& d : ch.dropped)
    out << "  " << s.joint(d.joint).name << ": " << d.reason << "\n";
  for (const std::string& w : ch.warnings) out << "warning: " << w << "\n";
}

void run_convert(const ConvertFlags& flags) {
  app::BvhConvertRequest request = flags.request;
  if (!flags.order.empty()) {
    request.order = parse_euler_order(flags.order);
    if (!request.order)
      throw std::invalid_argument(
          "bvh convert: --order: expected one of XYZ XZY YXZ YZX ZXY ZYX, got '" + flags.order +
          "'");
  }
  const app::BvhConvertResult result = app::run_bvh_convert(request);
  const Motion& motion = result.bvh.motion;
  std::cerr << "locoid: wrote " << request.output << " (" << motion.frames() << " frames at "
            << 1.0 / motion.frame_time_s << " fps)\n";
}

}  // namespace

void add_bvh_command(CLI::App& app) {
  CLI::App* bvh = app.add_subcommand("bvh", "BVH motion capture files: inspect and convert");
  bvh->require_subcommand(1);

  auto info_args = std::make_shared<app::BvhInfoRequest>();
  CLI::App* info = bvh->add_subcommand(
      "info", "List joints, chains (pelvis + five), frames, frame time and estimated units");
  info->add_option("FILE", info_args->file, "BVH file")->required();
  info->add_option("--scale", info_args->read.scale, "Multiply all lengths by this factor");
  info->callback([info_args] { run_info(*info_args); });

  auto conv_args = std::make_shared<ConvertFlags>();
  app::BvhConvertRequest& convert_request = conv_args->request;
  CLI::App* convert = bvh->add_subcommand(
      "convert", "Rewrite a BVH file, optionally at another frame rate or rotation order");
  convert->add_option("IN", convert_request.input, "input BVH file")->required();
  convert->add_option("-o,--output", convert_request.output, "output BVH file (written atomically)")
      ->required();
  convert->add_option("--fps", convert_request.fps, "resample to this frame rate (slerp)");
  convert->add_option("--order",
                      conv_args->order,
                      "rotation channel order for every 3-axis joint: XYZ XZY YXZ YZX ZXY ZYX");
  convert->add_option("--precision",
                      convert_request.write.precision,
                      "digits after the decimal point (default: shortest exact round trip)");
  convert->add_option("--scale", convert_request.read.scale, "multiply all lengths by this factor");
  convert->callback([conv_args] { run_convert(*conv_args); });
}

}  // namespace locoid::cli
