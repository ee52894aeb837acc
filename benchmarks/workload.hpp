/// @file
/// The paper's workload (Suleiman et al., ../shared/DESIGN.md 2.6 and 7): 10 trajectories of 1000
/// samples and seven models, preprocessing (output-only, order 10, p = 3), PS (10, m = 3, p = 3),
/// S1 and S2 (legs, 15, m = 3, p = 12), S3 (spine, 10, m = 3, p = 18), S4 and S5 (arms, 10, m = 3,
/// p = 12); block rows s = 2n. Data: fixed-seed random systems of those sizes, 30 dB output noise.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "reference/ident/state_space.hpp"

namespace locoid::bench {

struct WorkloadModel {
  const char* name;
  Eigen::Index n, m, p;
  std::vector<Experiment> experiments;
};

/// The seven models' data, built once on first use.
const std::vector<WorkloadModel>& paper_workload();

}  // namespace locoid::bench
