#include "reference/locomotion/sub_model_identification.hpp"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <sstream>
#include <stdexcept>
#include <string>

#include "reference/ident/detail/message_text.hpp"
#include "reference/ident/state_space.hpp"
#include "reference/locomotion/cascade.hpp"
#include "reference/locomotion/principal_outputs.hpp"
#include "reference/locomotion/sub_model_exchange.hpp"
#include "reference/locomotion/walking_part.hpp"

namespace locoid {
namespace {

// The least block rows an automatic size goes down to: s = 3, n = 2 (one oscillatory mode).
constexpr Eigen::Index kMinBlockRows = 3;

// The Hankel columns the captures give at block rows s, or -1 where a capture has fewer than 2s
// frames (identify's checks).
Eigen::Index hankel_columns(const std::vector<Experiment>& experiments, Eigen::Index s) {
  Eigen::Index K = 0;
  for (const Experiment& e : experiments) {
    if (e.samples() < 2 * s) return -1;
    K += e.samples() - 2 * s + 1;
  }
  return K;
}

// The most outputs the captures support at block rows s beside their m inputs: K >= 2s(m + p).
Eigen::Index outputs_that_fit(const std::vector<Experiment>& experiments, Eigen::Index s) {
  const Eigen::Index K = hankel_columns(experiments, s);
  return K < 0 ? -1 : K / (2 * s) - experiments.front().u.rows();
}

// The fewest leading principal outputs that hold kPrincipalVariance of the outputs' variance.
Eigen::Index principal_outputs_needed(const std::vector<Experiment>& experiments) {
  const Eigen::Index p = experiments.front().y.rows();
  const PrincipalOutputs all = principal_outputs(experiments, p);
  Eigen::VectorXd variance = Eigen::VectorXd::Zero(p);
  for (const Experiment& e : project_outputs(experiments, all))
    variance += e.y.rowwise().squaredNorm();
  const double total = variance.sum();
  double kept = 0;
  for (Eigen::Index k = 0; k < p; ++k) {
    kept += variance(k);
    if (kept >= kPrincipalVariance * total) return k + 1;
  }
  return p;
}

// `outputs`: the fewest a model of these captures can have (their principal outputs holding
// kPrincipalVariance).
[[noreturn]] void too_short(SubModelId id,
                            const std::vector<Experiment>& experiments,
                            Eigen::Index outputs,
                            const LocomotionModel& model) {
  const double dt = model.frame_time_s;
  const Eigen::Index s = kMinBlockRows;
  const Eigen::Index width = experiments.front().u.rows() + outputs;
  std::ostringstream o;
  o << std::fixed << std::setprecision(2) << "learn: " << to_string(id)
    << ": the captures are too short for even an order-2 model (s = " << s << " block rows): ";
  double total = 0;
  for (std::size_t j = 0; j < experiments.size(); ++j) {
    const double seconds = static_cast<double>(experiments[j].samples() - 1) * dt;
    total += seconds;
    const TrainingTrial& t = model.trials[j];
    o << (j > 0 ? ", " : "") << t.name << " " << seconds << " s";
    if (t.frames() < t.capture_frames)
      o << " (its walking part, " << part_seconds(t, dt) << " s of " << t.capture_frames * dt
        << " s)";
  }
  // Every capture needs 2s frames ((2s - 1) dt long), and all together 2s(m + p) + J (2s - 1)
  // frames, J fewer frame times.
  const auto J = static_cast<Eigen::Index>(experiments.size());
  const double each = static_cast<double>(2 * s - 1) * dt;
  const double all = static_cast<double>(2 * s * width + J * (2 * s - 2)) * dt;
  o << " (" << total << " s in all); expected each capture at least " << each << " s and " << all
    << " s in all (hint: ";
  if (total < all)
    o << "give more or longer walking captures, " << all - total << " s more walking in all";
  else
    o << "lengthen or leave out the captures under " << each << " s";
  o << "; docs/locomotion.md, \"Model sizes\")";
  throw std::invalid_argument(o.str());
}

SubModel identify_sub_model(SubModelId id,
                            const std::vector<Experiment>& experiments,
                            const SubModelSizes& sizes,
                            double state_memory_s,
                            const LocomotionModel& model) {
  const SubModelSize size = sub_model_size(id, experiments, sizes, model);
  const Eigen::Index s = size.block_rows;
  IdentifyOptions o;
  o.order = size.order;
  o.block_rows = s;
  o.remove_operating_point = true;
  if (cascade_link(id).input != CascadeInput::kNone)
    o.stability_margin = 1.0 - std::exp(-model.frame_time_s / state_memory_s);
  for (std::size_t j = 0; j < experiments.size(); ++j)
    if (experiments[j].samples() < 2 * s)
      throw std::invalid_argument(
          std::string("learn: ") + to_string(id) + ": " + model.trials[j].name + " has " +
          std::to_string(experiments[j].samples()) + " frames, expected at least 2 s = " +
          std::to_string(2 * s) + " (s = " + std::to_string(s) +
          " block rows) (hint: lower --block-rows, or leave the short capture out)");
  const bool principal = size.outputs < experiments.front().y.rows();
  const PrincipalOutputs basis =
      principal ? principal_outputs(experiments, size.outputs) : PrincipalOutputs{};
  IdentifyResult r;
  try {
    r = identify(principal ? project_outputs(experiments, basis) : experiments, o);
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument(std::string("learn: ") + to_string(id) + ": " + e.what());
  }
  if (principal) expand_outputs(r.model, r.operating_point, basis);
  SubModel m;
  m.principal_outputs = principal ? size.outputs : 0;
  m.model = std::move(r.model);
  m.operating_point = std::move(r.operating_point);
  m.x0 = std::move(r.x0);
  m.singular_values = std::move(r.singular_values);
  m.block_rows = r.block_rows;
  m.status = to_string(r.status);
  m.message = r.message;
  // identify's hint (--stability) is not a learn option, and not needed here: synthesis puts the
  // zig-zag model's gait modes on the unit circle and its other modes within it
  // (sustained_oscillator), so an unstable estimate does not make a walk grow.
  if (id == SubModelId::kPreprocessing && r.status == IdentifyStatus::kUnstable)
    m.message = "the zig-zag model's estimate has rho(A) = " +
                detail::rho_text(spectral_radius(m.model.A)) +
                " > 1; harmless: synthesis puts its gait modes on the unit circle and its other "
                "modes within it (sustained_oscillator), nothing to do";
  return m;
}

// What an identification costs, to split them between ranks: N r^2 for r = 2 s (m + p) rows, the
// cost of the R factor (the stream QR's 2 N r^2; gram's N (m + p) r grows the same way in s).
// Measured on six procedural walks of 4e3 frames (docs/scale.md), the R factor took 35-87 % of
// each sub-model's time and B/D most of the rest, by data-dependent paths no size predicts.
double identify_cost(SubModelId id,
                     const std::vector<Experiment>& experiments,
                     const SubModelSizes& sizes,
                     const LocomotionModel& model) {
  const SubModelSize size = sub_model_size(id, experiments, sizes, model);
  double samples = 0;
  for (const Experiment& e : experiments) samples += static_cast<double>(e.samples());
  const auto r =
      static_cast<double>(2 * size.block_rows * (experiments.front().u.rows() + size.outputs));
  return samples * r * r;
}

}  // namespace

SubModelSize sub_model_size(SubModelId id,
                            const std::vector<Experiment>& experiments,
                            const SubModelSizes& sizes,
                            const LocomotionModel& model) {
  const std::size_t k = static_cast<std::size_t>(id);
  const Eigen::Index cap = sizes.orders[k];
  const Eigen::Index p = experiments.front().y.rows();
  if (sizes.block_rows[k] > 0) return {cap, sizes.block_rows[k], p};
  // identify's default (s = 2n up to its cap of 20) where the data allow it, else the largest s
  // that fits.
  const Eigen::Index s_default = block_rows_default(experiments, cap);
  for (Eigen::Index s = s_default; s >= kMinBlockRows; --s)
    if (outputs_that_fit(experiments, s) >= p) return {std::min(cap, s - 1), s, p};
  const Eigen::Index needed = principal_outputs_needed(experiments);
  for (Eigen::Index s = s_default; s >= kMinBlockRows; --s)
    if (const Eigen::Index fit = outputs_that_fit(experiments, s); fit >= needed)
      return {std::min(cap, s - 1), s, std::min(fit, p)};
  too_short(id, experiments, needed, model);
}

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
          identify_cost(link.id, experiments[static_cast<std::size_t>(link.id)], sizes, model));
    }
  // Independent identifications: split between the ranks by their cost, each identified by one
  // rank and shared with all (every rank then holds the one-process model: the same sums in the
  // same order).
  const std::vector<int> owners = balanced_owners(costs, comm.size());
  std::vector<SubModelOutcome> outcomes(ids.size());
  for (std::size_t i = 0; i < ids.size(); ++i)
    if (owners[i] == comm.rank()) try {
        outcomes[i].model = identify_sub_model(
            ids[i], experiments[static_cast<std::size_t>(ids[i])], sizes, state_memory_s, model);
      } catch (const std::invalid_argument& e) {
        outcomes[i].error = e.what();
      }
  for (std::size_t i = 0; i < ids.size(); ++i)
    model.sub(ids[i]) = share_sub_model(comm, owners[i], outcomes[i]);
}

}  // namespace locoid
