#include "app/bvh.hpp"

#include <cmath>
#include <stdexcept>

#include "reference/skeleton/motion_ops.hpp"

namespace locoid::app {

BvhInfoResult run_bvh_info(const BvhInfoRequest& request) {
  BvhInfoResult out;
  out.bvh = io::read_bvh(request.file, request.read);
  out.chains = assign_chains(out.bvh.skeleton, &out.bvh.motion);
  out.units = estimate_units(out.bvh.skeleton, out.bvh.motion, out.chains);
  return out;
}

BvhConvertResult run_bvh_convert(const BvhConvertRequest& request) {
  BvhConvertResult out{io::read_bvh(request.input, request.read)};
  io::BvhFile& f = out.bvh;
  if (request.order) set_rotation_order(f.skeleton, f.motion, *request.order);
  if (request.fps != 0) {
    if (!(std::isfinite(request.fps) && request.fps > 0))
      throw std::invalid_argument("bvh convert: --fps: expected a rate > 0, got " +
                                  std::to_string(request.fps));
    f.motion = resample(f.skeleton, f.motion, 1.0 / request.fps);
  }
  io::write_bvh_file(request.output, f.skeleton, f.motion, request.write);
  return out;
}

}  // namespace locoid::app
