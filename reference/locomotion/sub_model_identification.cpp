#include "reference/locomotion/sub_model_identification.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

#include "reference/locomotion/cascade.hpp"
#include "reference/locomotion/sub_model_exchange.hpp"

namespace locoid {
namespace {

SubModel identify_sub_model(SubModelId id,
                            const std::vector<Experiment>& experiments,
                            const SubModelSizes& sizes,
                            double state_memory_s,
                            double frame_time_s) {
  const std::size_t k = static_cast<std::size_t>(id);
  IdentifyOptions o;
  o.order = sizes.orders[k];
  o.block_rows = sizes.block_rows[k];
  o.remove_operating_point = true;
  if (cascade_link(id).input != CascadeInput::kNone)
    o.stability_margin = 1.0 - std::exp(-frame_time_s / state_memory_s);
  const Eigen::Index s = o.block_rows > 0 ? o.block_rows : block_rows_default(experiments, o.order);
  for (std::size_t j = 0; j < experiments.size(); ++j)
    if (experiments[j].samples() < 2 * s)
      throw std::invalid_argument(
          std::string("learn: ") + to_string(id) + ": capture " + std::to_string(j) + " has " +
          std::to_string(experiments[j].samples()) + " frames, expected at least 2 s = " +
          std::to_string(2 * s) + " (s = " + std::to_string(s) +
          " block rows) (hint: lower --orders or --block-rows, or leave the short capture out)");
  IdentifyResult r;
  try {
    r = identify(experiments, o);
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument(std::string("learn: ") + to_string(id) + ": " + e.what());
  }
  SubModel m;
  m.model = std::move(r.model);
  m.operating_point = std::move(r.operating_point);
  m.x0 = std::move(r.x0);
  m.singular_values = std::move(r.singular_values);
  m.block_rows = r.block_rows;
  m.status = to_string(r.status);
  m.message = r.message;
  return m;
}

// What an identification costs, to split them between ranks: N r^2 for r = 2 s (m + p) rows, the
// cost of the R factor (the stream QR's 2 N r^2; gram's N (m + p) r grows the same way in s).
// Measured on six procedural walks of 4e3 frames (docs/scale.md), the R factor took 35-87 % of
// each sub-model's time and B/D most of the rest, by data-dependent paths no size predicts.
double identify_cost(SubModelId id,
                     const std::vector<Experiment>& experiments,
                     const SubModelSizes& sizes) {
  const std::size_t k = static_cast<std::size_t>(id);
  const Eigen::Index s = sizes.block_rows[k] > 0 ? sizes.block_rows[k]
                                                 : block_rows_default(experiments, sizes.orders[k]);
  double samples = 0;
  for (const Experiment& e : experiments) samples += static_cast<double>(e.samples());
  const auto r =
      static_cast<double>(2 * s * (experiments.front().u.rows() + experiments.front().y.rows()));
  return samples * r * r;
}

}  // namespace

void identify_cascade_step(int step,
                           const std::array<std::vector<Experiment>, kSubModelCount>& experiments,
                           const SubModelSizes& sizes,
                           double state_memory_s,
                           LocomotionModel& model,
                           Communicator& comm) {
  std::vector<SubModelId> ids;
  std::vector<double> costs;
  for (const CascadeLink& link : kCascade)
    if (link.step == step) {
      ids.push_back(link.id);
      costs.push_back(
          identify_cost(link.id, experiments[static_cast<std::size_t>(link.id)], sizes));
    }
  // Independent identifications: split between the ranks by their cost, each identified by one
  // rank and shared with all (every rank then holds the one-process model: the same sums in the
  // same order).
  const std::vector<int> owners = balanced_owners(costs, comm.size());
  std::vector<SubModelOutcome> outcomes(ids.size());
  for (std::size_t i = 0; i < ids.size(); ++i)
    if (owners[i] == comm.rank()) try {
        outcomes[i].model = identify_sub_model(ids[i],
                                               experiments[static_cast<std::size_t>(ids[i])],
                                               sizes,
                                               state_memory_s,
                                               model.frame_time_s);
      } catch (const std::invalid_argument& e) {
        outcomes[i].error = e.what();
      }
  for (std::size_t i = 0; i < ids.size(); ++i)
    model.sub(ids[i]) = share_sub_model(comm, owners[i], outcomes[i]);
}

}  // namespace locoid
