/// @file
/// Discrete-time LTI state-space models and multi-experiment data, the types every layer shares.
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

namespace locoid {

/// x_{t+1} = A x_t + B u_t,  y_t = C x_t + D u_t.
/// Unique only up to a similarity transform: compare models through invariants (metrics/).
/// Shapes: A n x n, B n x m, C p x n, D p x m; m = 0 gives an output-only model.
struct StateSpaceModel {
  Eigen::MatrixXd A, B, C, D;

  Eigen::Index states() const { return A.rows(); }
  Eigen::Index inputs() const { return B.cols(); }
  Eigen::Index outputs() const { return C.rows(); }
};

/// One experiment (a record with its own initial state). Columns are samples: u is m x N, y is p x
/// N.
struct Experiment {
  Eigen::MatrixXd u;
  Eigen::MatrixXd y;

  Eigen::Index samples() const { return y.cols(); }
};

/// Per-channel means removed before identification: y - y_mean = G(u - u_mean).
/// Empty vectors mean no operating point was removed.
struct OperatingPoint {
  Eigen::VectorXd u_mean;  ///< m entries, or empty
  Eigen::VectorXd y_mean;  ///< p entries, or empty
};

/// Throws std::invalid_argument naming the offending matrix unless A, B, C, D have consistent
/// shapes and are finite. `who` prefixes the message (e.g. the file the model came from).
void validate_model(const StateSpaceModel& model, const std::string& who);

/// Simulates the model from x0 over the columns of u (m x N); returns y (p x N).
/// Throws std::invalid_argument if u has the wrong number of rows or x0 the wrong size.
Eigen::MatrixXd simulate(const StateSpaceModel& model,
                         const Eigen::Ref<const Eigen::MatrixXd>& u,
                         const Eigen::Ref<const Eigen::VectorXd>& x0);

/// simulate() over one chunk of a longer record: starts from x (the state at the chunk's first
/// sample) and leaves x at the state after its last, so consecutive chunks give the record's y.
Eigen::MatrixXd simulate_continue(const StateSpaceModel& model,
                                  const Eigen::Ref<const Eigen::MatrixXd>& u,
                                  Eigen::VectorXd& x);

/// Free response only: the p x N output C A^t x0, t = 0..N-1 (for output-only models).
Eigen::MatrixXd simulate_free(const StateSpaceModel& model,
                              const Eigen::Ref<const Eigen::VectorXd>& x0,
                              Eigen::Index samples);

/// The Markov parameters D, CB, CAB, ..., C A^{count-2} B, stacked vertically: (count p) x m.
Eigen::MatrixXd markov_parameters(const StateSpaceModel& model, Eigen::Index count);

/// The extended observability matrix [C; CA; ...; C A^{blocks-1}], (blocks p) x n.
Eigen::MatrixXd observability_matrix(const StateSpaceModel& model, Eigen::Index blocks);

/// Largest eigenvalue modulus of A (0 for n = 0).
double spectral_radius(const Eigen::Ref<const Eigen::MatrixXd>& A);

}  // namespace locoid
