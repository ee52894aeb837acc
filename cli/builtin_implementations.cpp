#include "cli/builtin_implementations.hpp"

#include "peers/slicot/slicot_identify.hpp"

namespace locoid::cli {

Implementation reference_implementation() {
  Implementation i;
  i.name = "reference";
  i.identify = [](std::span<const Experiment> experiments, const IdentifyOptions& options) {
    return identify(experiments, options);
  };
  return i;
}

Implementation slicot_implementation() {
  Implementation i;
  i.name = "slicot";
  i.identify = [](std::span<const Experiment> experiments, const IdentifyOptions& options) {
    return slicot::slicot_identify(
        experiments, options.order, options.block_rows, slicot::SlicotMethod::kCombined);
  };
  return i;
}

}  // namespace locoid::cli
