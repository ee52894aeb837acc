// The C++ half of the h5py interop test (driven by hdf5_interop.py through ctest):
//   hdf5_interop check-dataset FILE        reads the dataset h5py wrote and checks every value
//   hdf5_interop check-output-only FILE    the same for h5py's output-only (m = 0) dataset
//   hdf5_interop write-model FILE          writes the model the Python side checks
//   hdf5_interop write-output-only FILE    writes an output-only model (B (n, 0), D (p, 0))
// The values follow formulas that hdf5_interop.py repeats, so each side checks the other exactly.
#include <cstdio>
#include <exception>
#include <string>

#include "reference/io/hdf5_files.hpp"

namespace {

using namespace locoid;

int failures = 0;

void check(bool ok, const std::string& what) {
  if (!ok) {
    std::fprintf(stderr, "FAILED: %s\n", what.c_str());
    ++failures;
  }
}

// Sample t, channel k of experiment j (exact in float32 too): u is 1000 j + t + k / 8,
// y is -(1000 j + t) - k / 4.
double u_value(int j, Eigen::Index t, Eigen::Index k) {
  return 1000.0 * j + static_cast<double>(t) + static_cast<double>(k) / 8;
}
double y_value(int j, Eigen::Index t, Eigen::Index k) {
  return -(1000.0 * j + static_cast<double>(t)) - static_cast<double>(k) / 4;
}
// Entry (i, c) of matrix number `which` (A = 1, B = 2, C = 3, D = 4): 100 which + 10 i + c.
double matrix_value(int which, Eigen::Index i, Eigen::Index c) {
  return 100.0 * which + 10.0 * static_cast<double>(i) + static_cast<double>(c);
}

Eigen::MatrixXd matrix_of(int which, Eigen::Index rows, Eigen::Index cols) {
  Eigen::MatrixXd M(rows, cols);
  for (Eigen::Index i = 0; i < rows; ++i)
    for (Eigen::Index c = 0; c < cols; ++c) M(i, c) = matrix_value(which, i, c);
  return M;
}

void check_matrix(const Eigen::MatrixXd& M,
                  int which,
                  Eigen::Index rows,
                  Eigen::Index cols,
                  const std::string& name) {
  check(M.rows() == rows && M.cols() == cols, name + " shape");
  if (M.rows() == rows && M.cols() == cols)
    check(M == matrix_of(which, rows, cols), name + " values");
}

void check_experiment(const Experiment& e, int j, Eigen::Index N, Eigen::Index m, Eigen::Index p) {
  const std::string name = "experiment " + std::to_string(j);
  check(e.u.rows() == m && e.u.cols() == N, name + " u is m x N");
  check(e.y.rows() == p && e.y.cols() == N, name + " y is p x N");
  if (failures > 0) return;
  for (Eigen::Index t = 0; t < N; ++t) {
    for (Eigen::Index k = 0; k < m; ++k)
      check(e.u(k, t) == u_value(j, t, k),
            name + " u(" + std::to_string(k) + ", " + std::to_string(t) + ")");
    for (Eigen::Index k = 0; k < p; ++k)
      check(e.y(k, t) == y_value(j, t, k),
            name + " y(" + std::to_string(k) + ", " + std::to_string(t) + ")");
  }
}

// Written by hdf5_interop.py write_dataset: m = 2, p = 3, n = 4; experiment 000 has N = 50 and
// x0, experiment 001 has N = 40, u stored as float32 and gzip-compressed chunks.
void check_dataset(const std::string& file) {
  const io::DatasetFile d = io::read_dataset(file);
  check(d.experiments.size() == 2, "two experiments");
  if (d.experiments.size() != 2) return;
  check_experiment(d.experiments[0], 0, 50, 2, 3);
  check_experiment(d.experiments[1], 1, 40, 2, 3);
  check(d.x0.size() == 2 && d.x0[0].has_value() && !d.x0[1].has_value(), "x0 only on 000");
  if (d.x0[0]) check(*d.x0[0] == Eigen::Vector4d(0.5, -1, 2, 0), "x0 values");
  check(d.dt == 0.02, "dt");
  check(d.truth.has_value(), "truth present");
  if (d.truth) {
    check_matrix(d.truth->A, 1, 4, 4, "A");
    check_matrix(d.truth->B, 2, 4, 2, "B");
    check_matrix(d.truth->C, 3, 3, 4, "C");
    check_matrix(d.truth->D, 4, 3, 2, "D");
  }
  const io::Attributes expected = {{"seed", std::int64_t{42}},
                                   {"snr_db", 30.5},
                                   {"generator", std::string("h5py ü")},
                                   {"label", std::string("fixed")},
                                   {"count", std::int64_t{7}}};
  check(d.truth_attributes == expected,
        "truth attributes (int64, float, vlen and fixed strings, uint32)");
}

// Written by hdf5_interop.py write_output_only: m = 0 (u has shape (30, 0)), p = 2, no truth.
void check_output_only(const std::string& file) {
  const io::DatasetFile d = io::read_dataset(file);
  check(d.experiments.size() == 1, "one experiment");
  if (d.experiments.size() == 1) check_experiment(d.experiments[0], 0, 30, 0, 2);
  check(!d.truth.has_value() && !d.dt.has_value(), "no truth, no dt");
}

io::ModelFile model_of(Eigen::Index n, Eigen::Index m, Eigen::Index p) {
  io::ModelFile f;
  f.model = {matrix_of(1, n, n), matrix_of(2, n, m), matrix_of(3, p, n), matrix_of(4, p, m)};
  f.implementation = "reference";
  f.seconds = 0.25;
  return f;
}

// Checked by hdf5_interop.py check_model: n = 3, m = 2, p = 4.
void write_model(const std::string& file) {
  io::ModelFile f = model_of(3, 2, 4);
  f.x0 = {Eigen::Vector3d(1, 2, 3), Eigen::Vector3d(-1, -2, -3)};
  f.singular_values = Eigen::Vector4d(10, 5, 1, 0.5);
  f.operating_point.u_mean = Eigen::Vector2d(0.5, 1.5);
  f.operating_point.y_mean = Eigen::Vector4d(1, 2, 3, 4);
  f.attributes = {{"order", std::int64_t{3}},
                  {"block_rows", std::int64_t{8}},
                  {"condition", 2.5},
                  {"status", std::string("success ✓")}};
  io::write_model(file, f);
}

// Checked by hdf5_interop.py check_output_only_model: n = 3, m = 0, p = 2.
void write_output_only(const std::string& file) { io::write_model(file, model_of(3, 0, 2)); }

}  // namespace

int main(int argc, char** argv) {
  if (argc != 3) {
    std::fprintf(stderr,
                 "usage: %s check-dataset|check-output-only|write-model|write-output-only FILE\n",
                 argv[0]);
    return 2;
  }
  const std::string mode = argv[1], file = argv[2];
  try {
    if (mode == "check-dataset")
      check_dataset(file);
    else if (mode == "check-output-only")
      check_output_only(file);
    else if (mode == "write-model")
      write_model(file);
    else if (mode == "write-output-only")
      write_output_only(file);
    else {
      std::fprintf(stderr, "unknown mode %s\n", mode.c_str());
      return 2;
    }
  } catch (const std::exception& error) {
    std::fprintf(stderr, "error: %s\n", error.what());
    return 1;
  }
  return failures == 0 ? 0 : 1;
}
