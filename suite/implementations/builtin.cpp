#include "suite/implementations/builtin.hpp"

#include <utility>

#include "peers/slicot/slicot_identify.hpp"
#include "reference/io/model_file_attributes.hpp"

namespace locoid::suite {
namespace {

Implementation slicot_implementation(const char* name, slicot::SlicotMethod method) {
  Implementation i;
  i.name = name;
  i.identify = [method](std::span<const Experiment> experiments, const IdentifyOptions& options) {
    return builtin_identification(
        slicot::slicot_identify(experiments, options.order, options.block_rows, method));
  };
  return i;
}

}  // namespace

Identification builtin_identification(IdentifyResult result) {
  Identification out;
  out.status = to_string(result.status);
  out.message = result.message;
  out.seconds = result.seconds.total;
  out.seconds_source = "implementation";
  for (const auto& [stage, seconds] : io::stage_seconds(result.seconds))
    out.stage_seconds[stage] = seconds;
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

std::vector<Implementation> slicot_implementations() {
  return {slicot_implementation("slicot", slicot::SlicotMethod::kCombined),
          slicot_implementation("slicot-moesp", slicot::SlicotMethod::kMoesp),
          slicot_implementation("slicot-n4sid", slicot::SlicotMethod::kN4sid)};
}

}  // namespace locoid::suite
