/// @file
/// numpy <-> Eigen. Inputs: any real numeric array (float64 without conversion; integers and other
/// floats converted) of the expected rank and shape, else ValueError "<what>: expected ..., got
/// ...". Outputs: read-only numpy views of matrices owned by a Python object (no copy), kept
/// alive by it.
#pragma once

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <Eigen/Core>
#include <string>

namespace locoid::python {

/// A time series (N, channels), one row per sample as in the files, as the channels x N matrix
/// the C++ side uses (columns are samples). `channels` < 0 accepts any number.
Eigen::MatrixXd samples_from_numpy(pybind11::handle array,
                                   const std::string& what,
                                   Eigen::Index channels = -1);

/// A rows x cols matrix (A, B, C, D); < 0 accepts any size.
Eigen::MatrixXd matrix_from_numpy(pybind11::handle array,
                                  const std::string& what,
                                  Eigen::Index rows = -1,
                                  Eigen::Index cols = -1);

/// A vector of `size` entries (< 0: any).
Eigen::VectorXd vector_from_numpy(pybind11::handle array,
                                  const std::string& what,
                                  Eigen::Index size = -1);

/// A read-only view of `m` (rows x cols, column-major: an F-ordered array) kept alive by `owner`.
pybind11::array matrix_view(const Eigen::MatrixXd& m, pybind11::handle owner);

/// A read-only (N, channels) C-ordered view of a channels x N matrix of samples.
pybind11::array samples_view(const Eigen::MatrixXd& m, pybind11::handle owner);

/// A read-only view of a vector.
pybind11::array vector_view(const Eigen::VectorXd& v, pybind11::handle owner);

/// Owning copies, for values that have no owner on the Python side.
pybind11::array samples_copy(const Eigen::MatrixXd& m);
pybind11::array matrix_copy(const Eigen::MatrixXd& m);

}  // namespace locoid::python
