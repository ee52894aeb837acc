/// @file
/// The one check of a set of experiments and the one shape-mismatch message, shared by identify,
/// the SLICOT peer and the other entry points that take experiments or matrices from a caller.
/// Every message reads "WHO: WHAT: expected EXPECTED, got GOT (hint: HINT)".
#pragma once

#include <Eigen/Core>
#include <span>
#include <string>

#include "reference/ident/state_space.hpp"

namespace locoid {

/// Throws std::invalid_argument("who: what: expected ..., got ... (hint: ...)").
[[noreturn]] void fail_shape(const std::string& who,
                             const std::string& what,
                             const std::string& expected,
                             const std::string& got,
                             const std::string& hint = {});

/// "rows x cols", as the shape messages print it.
std::string shape_text(Eigen::Index rows, Eigen::Index cols);

/// fail_shape unless M is rows x cols.
void check_shape(const std::string& who,
                 const std::string& what,
                 const Eigen::Ref<const Eigen::MatrixXd>& M,
                 Eigen::Index rows,
                 Eigen::Index cols,
                 const std::string& hint = {});

/// Whether an output-only experiment (m = 0) may leave u as 0 x 0 instead of 0 x N. Scoring
/// accepts both (nothing is read from u); identification wants 0 x N, whose columns it slices.
enum class EmptyInputs { kZeroByN, kZeroByNOrEmpty };

/// Throws std::invalid_argument (prefixed by `who`) unless the experiments are non-empty, agree
/// with experiment 0 in m and p, have one u column per y column, p >= 1 (m = 0 is allowed:
/// output-only) and only finite values.
void check_experiments(std::span<const Experiment> experiments,
                       const std::string& who,
                       EmptyInputs empty_inputs = EmptyInputs::kZeroByN);

}  // namespace locoid
