#include "reference/locomotion/contacts.hpp"

#include <algorithm>
#include <cmath>

namespace locoid {
namespace {

std::size_t as_size(Eigen::Index j) { return static_cast<std::size_t>(j); }

Eigen::Index frames(double s, double dt) { return static_cast<Eigen::Index>(std::lround(s / dt)); }

// Runs of `true` longer than min_frames, after gaps shorter than max_gap frames were filled.
std::vector<std::pair<Eigen::Index, Eigen::Index>> true_runs(std::vector<bool> c,
                                                             Eigen::Index min_frames,
                                                             Eigen::Index max_gap) {
  const auto n = static_cast<Eigen::Index>(c.size());
  for (Eigen::Index t = 0; t < n;) {
    if (c[as_size(t)]) {
      ++t;
      continue;
    }
    Eigen::Index e = t;
    while (e < n && !c[as_size(e)]) ++e;
    if (t > 0 && e < n && e - t < max_gap)
      for (Eigen::Index k = t; k < e; ++k) c[as_size(k)] = true;
    t = e;
  }
  std::vector<std::pair<Eigen::Index, Eigen::Index>> runs;
  for (Eigen::Index t = 0; t < n;) {
    if (!c[as_size(t)]) {
      ++t;
      continue;
    }
    Eigen::Index e = t;
    while (e < n && c[as_size(e)]) ++e;
    if (e - t >= min_frames) runs.emplace_back(t, e);  // [t, e)
    t = e;
  }
  return runs;
}

}  // namespace

FootTrack foot_track(std::vector<Eigen::Vector3d> toe,
                     double dt,
                     double floor_m,
                     double walking_speed,
                     const FootLockTuning& o) {
  const auto N = static_cast<Eigen::Index>(toe.size());
  FootTrack f{std::move(toe),
              std::vector<double>(as_size(N)),
              std::vector<bool>(as_size(N)),
              std::vector<bool>(as_size(N))};
  for (Eigen::Index t = 0; t < N; ++t) {
    const std::size_t a = as_size(std::max<Eigen::Index>(t - 1, 0));
    const std::size_t b = as_size(std::min<Eigen::Index>(t + 1, N - 1));
    const Eigen::Vector3d d = f.toe[b] - f.toe[a];
    const double v = std::hypot(d.x(), d.z()) / (dt * static_cast<double>(b - a));
    const double h = f.toe[as_size(t)].y() - floor_m;
    f.speed[as_size(t)] = v;
    f.contact[as_size(t)] = h < o.contact_height_m && v < o.contact_speed_fraction * walking_speed;
    f.on_floor[as_size(t)] =
        h < o.floor_contact_height_m && v < o.floor_contact_speed_fraction * walking_speed;
  }
  return f;
}

void add_support_contacts(std::array<FootTrack, 2>& feet,
                          double floor_m,
                          double walking_speed,
                          const FootLockTuning& o) {
  for (std::size_t i = 0; i < feet[0].toe.size(); ++i) {
    if (feet[0].contact[i] || feet[1].contact[i]) continue;
    const std::size_t slow = feet[0].speed[i] <= feet[1].speed[i] ? 0 : 1;
    if (feet[slow].toe[i].y() - floor_m < o.contact_height_m &&
        (feet[1 - slow].speed[i] > o.support_swing_speed_fraction * walking_speed ||
         feet[slow].speed[i] < o.support_speed_fraction * walking_speed))
      feet[slow].contact[i] = true;
  }
}

std::vector<ContactRun> contact_runs(const FootTrack& foot, double dt, const FootLockTuning& o) {
  const auto N = static_cast<Eigen::Index>(foot.toe.size());
  const auto core = true_runs(foot.contact, frames(o.min_contact_s, dt), frames(o.max_gap_s, dt));
  std::vector<ContactRun> runs;
  for (const auto& [b, e] : core) runs.push_back({b, e, b, e});
  for (std::size_t r = 0; r < runs.size(); ++r) {
    const Eigen::Index limit = std::min(r + 1 < runs.size() ? runs[r + 1].begin : N,
                                        runs[r].end + frames(o.max_floor_extension_s, dt));
    while (runs[r].end < limit && foot.on_floor[as_size(runs[r].end)]) ++runs[r].end;
  }
  return runs;
}

}  // namespace locoid
