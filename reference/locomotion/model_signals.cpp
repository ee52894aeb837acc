#include "reference/locomotion/model_signals.hpp"

#include <utility>

#include "reference/locomotion/cascade.hpp"

namespace locoid {

ExpMapReference model_reference(const LocomotionModel& model) {
  ExpMapReference reference;
  for (const CascadeLink& link : kCascade) {
    const Eigen::VectorXd& mean = model.sub(link.id).operating_point.y_mean;
    if (link.output == CascadeOutput::kPelvisRotation) reference.pelvis = mean;
    if (link.output == CascadeOutput::kChain) reference.chains[link.chain] = mean;
  }
  return reference;
}

GaitSignals model_signals(const LocomotionModel& model, const Capture& capture, Motion* resampled) {
  check_same_layout(model.skeleton, "the model", capture.skeleton, capture.name);
  PreparedCapture prepared = prepare_capture(capture, model.frame_time_s, model.chains.pelvis);
  const ExpMapReference reference = model_reference(model);
  GaitSignals g = extract_gait_signals(
      prepared, model.chains, model.meters_per_unit, model.cutoff_hz, capture.name, &reference);
  if (resampled != nullptr) *resampled = std::move(prepared.capture.motion);
  return g;
}

}  // namespace locoid
