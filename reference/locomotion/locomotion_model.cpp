#include "reference/locomotion/locomotion_model.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "reference/locomotion/cascade.hpp"

namespace locoid {
namespace {

std::string str(Eigen::Index k) { return std::to_string(k); }

[[noreturn]] void fail(const std::string& field,
                       const std::string& problem,
                       const std::string& hint = {}) {
  throw std::invalid_argument(field + ": " + problem +
                              (hint.empty() ? "" : " (hint: " + hint + ")"));
}

void check_finite(const std::string& field, const Eigen::MatrixXd& M) {
  if (!M.allFinite()) fail(field, "expected finite values, found NaN or Inf");
}

void check_sub_model(const LocomotionModel& m, SubModelId id) {
  const SubModel& s = m.sub(id);
  const std::string g = std::string("/") + to_string(id);
  const auto [inputs, outputs] = cascade_sizes(m.chains, id);
  validate_model(s.model, g);
  const Eigen::Index n = s.model.states();
  if (s.model.inputs() != inputs)
    fail(g + "/B",
         "expected " + str(inputs) + " inputs (columns), found " + str(s.model.inputs()),
         "PS has 4 inputs, S1..S5 3, the preprocessing model none");
  if (s.model.outputs() != outputs)
    fail(g + "/C",
         "expected " + str(outputs) + " outputs (rows: 3 per joint of its chain), found " +
             str(s.model.outputs()));
  if (s.operating_point.u_mean.size() != inputs)
    fail(g + "/operating_point/u_mean",
         "expected " + str(inputs) + " entries, found " + str(s.operating_point.u_mean.size()));
  if (s.operating_point.y_mean.size() != outputs)
    fail(g + "/operating_point/y_mean",
         "expected " + str(outputs) + " entries, found " + str(s.operating_point.y_mean.size()));
  check_finite(g + "/operating_point/u_mean", s.operating_point.u_mean);
  check_finite(g + "/operating_point/y_mean", s.operating_point.y_mean);
  if (s.x0.size() != m.trials.size())
    fail(g + "/x0",
         "expected one initial state per training trial (" +
             str(static_cast<Eigen::Index>(m.trials.size())) + "), found " +
             str(static_cast<Eigen::Index>(s.x0.size())));
  for (std::size_t j = 0; j < s.x0.size(); ++j) {
    if (s.x0[j].size() != n)
      fail(g + "/x0/" + std::to_string(j),
           "expected " + str(n) + " entries (n), found " + str(s.x0[j].size()));
    check_finite(g + "/x0/" + std::to_string(j), s.x0[j]);
  }
  if (s.block_rows <= n)
    fail(g,
         "attribute block_rows: expected more than the order " + str(n) + ", found " +
             str(s.block_rows));
}

}  // namespace

Eigen::Index stride_frames(const LocomotionModel& model) {
  return std::max<Eigen::Index>(1,
                                std::lround(2.0 / (model.step_frequency_hz * model.frame_time_s)));
}

void validate_locomotion_model(const LocomotionModel& m) {
  const std::string tuning = tuning_error(m.tuning);
  if (!tuning.empty()) fail("/tuning", tuning, "write it with this version's locoid learn");
  if (!std::isfinite(m.floor_m))
    fail("attribute floor_m of /", "expected a finite height, found " + std::to_string(m.floor_m));
  if (!(m.stance_height_m >= 0) || !std::isfinite(m.stance_height_m))
    fail("attribute stance_height_m of /",
         "expected a finite height >= 0, found " + std::to_string(m.stance_height_m));
  if (m.swing_height_m.size() != 0 &&
      (m.swing_height_m.size() != kSwingProfileBins || !(m.swing_height_m.array() >= 0).all() ||
       !m.swing_height_m.allFinite()))
    fail("/swing_height_m",
         "expected " + std::to_string(kSwingProfileBins) +
             " finite heights >= 0 (or none), found " + std::to_string(m.swing_height_m.size()) +
             " values, NaN, Inf or < 0 among them");
  check_finite("/turn_gain", m.turn_gain);
  if (!(m.turn_input_limit.array() >= 0).all())
    fail("/turn_input_limit", "expected two values >= 0 (or Inf: unclamped), found NaN or < 0");
  if (!(m.turn_response_limit.array() >= 0).all())
    fail("/turn_response_limit",
         "expected three values >= 0 (or Inf: unclamped), found NaN or < 0");
  const int joints = m.skeleton.size();
  if (joints == 0) fail("/skeleton", "expected at least one joint, found none");
  if (m.chains.pelvis < 0 || m.chains.pelvis >= joints)
    fail("/skeleton", "expected a pelvis joint, found index " + std::to_string(m.chains.pelvis));
  for (Chain c : kAllChains) {
    const auto& chain = m.chains.chain(c);
    if (chain.empty())
      fail("/skeleton",
           "expected joints in the " + std::string(to_string(c)) + " chain, found none");
    for (int j : chain)
      if (j < 0 || j >= joints)
        fail("/skeleton", "chain joint index " + std::to_string(j) + " out of range");
  }
  if (m.lower_neck < 0 || m.lower_neck >= static_cast<int>(m.chains.chain(Chain::kSpine).size()))
    fail("attribute lower_neck of /",
         "expected a position in the spine chain (0.." +
             std::to_string(m.chains.chain(Chain::kSpine).size() - 1) + "), found " +
             std::to_string(m.lower_neck));
  const auto positive = [](const char* field, double v) {
    if (!(std::isfinite(v) && v > 0))
      fail(std::string("attribute ") + field + " of /",
           "expected a positive number, found " + std::to_string(v));
  };
  positive("frame_time_s", m.frame_time_s);
  positive("meters_per_unit", m.meters_per_unit);
  positive("step_frequency_hz", m.step_frequency_hz);
  positive("cutoff_hz", m.cutoff_hz);
  positive("pelvis_height_m", m.pelvis_height_m);
  positive("mean_speed_m_s", m.mean_speed_m_s);
  if (m.cutoff_hz >= 0.5 / m.frame_time_s)
    fail("attribute cutoff_hz of /",
         "expected a cutoff below the Nyquist frequency " + std::to_string(0.5 / m.frame_time_s) +
             " Hz, found " + std::to_string(m.cutoff_hz));
  if (m.template_frame.size() != m.skeleton.channel_count())
    fail("/template_frame",
         "expected " + std::to_string(m.skeleton.channel_count()) +
             " channel values (the skeleton's channels), found " + str(m.template_frame.size()));
  check_finite("/template_frame", m.template_frame);
  if (m.trials.empty()) fail("/training", "expected at least one training trial, found none");
  for (std::size_t k = 0; k < kSubModelCount; ++k) check_sub_model(m, static_cast<SubModelId>(k));
  for (std::size_t j = 0; j < m.trials.size(); ++j) {
    const TrainingTrial& t = m.trials[j];
    const std::string g = "/training/" + std::to_string(j);
    const Eigen::Index N = t.frames();
    if (t.pelvis_rotation.cols() != N)
      fail(g + "/pelvis_rotation",
           "expected " + str(N) + " samples (as zigzag), found " + str(t.pelvis_rotation.cols()));
    for (Chain c : kAllChains) {
      const Eigen::MatrixXd& s = t.chains[c];
      const Eigen::Index rows = 3 * static_cast<Eigen::Index>(m.chains.chain(c).size());
      if (s.rows() != rows || s.cols() != N)
        fail(g + "/" + std::string(to_string(c)),
             "expected shape (" + str(N) + ", " + str(rows) + "), found (" + str(s.cols()) + ", " +
                 str(s.rows()) + ")");
      check_finite(g + "/" + std::string(to_string(c)), s);
    }
    check_finite(g + "/zigzag_local", t.zigzag_local);
    check_finite(g + "/pelvis_rotation", t.pelvis_rotation);
    if (!(std::isfinite(t.speed_m_s) && t.speed_m_s >= 0))
      fail(g,
           "attribute speed_m_s: expected a non-negative speed, found " +
               std::to_string(t.speed_m_s));
    if (!(t.first_frame >= 0 && t.first_frame + N <= t.capture_frames))
      fail(g,
           "attributes first_frame, capture_frames: expected the " + str(N) +
               " frames of the trial within the capture, found frames " +
               std::to_string(t.first_frame) + ".." + str(t.first_frame + N) + " of " +
               std::to_string(t.capture_frames));
  }
}

}  // namespace locoid
