/// @file
/// Principal outputs (docs/locomotion.md, "Model sizes"): a chain of many joints captured for a
/// few seconds gives fewer Hankel columns than the R factor of its full output needs (2s(m + p),
/// identify's check), while its joint angles move together (a spine of six joints bends as one
/// or two curves). Such a sub-model is identified on the leading principal components of its
/// outputs and expanded back to every joint: y = y_mean + U y_r, so the model file, synthesis and
/// every consumer see an ordinary p-output model whose C and D have rank at most the kept count.
#pragma once

#include <vector>

#include "reference/ident/state_space.hpp"

namespace locoid {

/// The pooled mean and the leading principal directions of the outputs of a set of experiments.
struct PrincipalOutputs {
  Eigen::VectorXd mean;   ///< p: the outputs' mean over every sample of every experiment
  Eigen::MatrixXd basis;  ///< p x k, orthonormal columns, largest variance first
};

/// The `count` leading principal directions of `experiments`' outputs (the eigenvectors of their
/// pooled covariance; 1 <= count <= p).
PrincipalOutputs principal_outputs(const std::vector<Experiment>& experiments, Eigen::Index count);

/// The experiments with their outputs replaced by U^T (y - mean).
std::vector<Experiment> project_outputs(const std::vector<Experiment>& experiments,
                                        const PrincipalOutputs& principal);

/// A model identified on the projected outputs, as a model of the full ones: C = U C_r, D = U
/// D_r, y_mean = mean + U y_r_mean (the operating point identify removed from the projections).
void expand_outputs(StateSpaceModel& model,
                    OperatingPoint& operating_point,
                    const PrincipalOutputs& principal);

}  // namespace locoid
