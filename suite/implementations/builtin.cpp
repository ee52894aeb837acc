#include "suite/implementations/builtin.hpp"

#include <utility>

#include "peers/slicot/slicot_identify.hpp"

namespace locoid::suite {

Identification builtin_identification(IdentifyResult result) {
  Identification out;
  out.status = to_string(result.status);
  out.message = result.message;
  out.seconds = result.seconds.total;
  out.seconds_source = "implementation";
  out.result = std::move(result);
  return out;
}

Implementation reference_implementation() {
  Implementation i;
  i.name = "reference";
  i.identify = [](std::span<const Experiment> experiments, const IdentifyOptions& options) {
    return builtin_identification(identify(experiments, options));
  };
  return i;
}

Implementation slicot_implementation() {
  Implementation i;
  i.name = "slicot";
  i.identify = [](std::span<const Experiment> experiments, const IdentifyOptions& options) {
    return builtin_identification(
        slicot::slicot_identify(experiments, options.order, options.block_rows));
  };
  return i;
}

}  // namespace locoid::suite
