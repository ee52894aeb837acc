#include "reference/io/hdf5_files.hpp"

#include <cmath>
#include <string>
#include <utility>

#include "reference/io/dataset_checks.hpp"
#include "reference/io/file_error.hpp"
#include "reference/io/hdf5_detail.hpp"

namespace locoid::io {
namespace {

namespace fs = std::filesystem;
using detail::Hdf5Node;
using detail::index_name;

using detail::kDatasetFormat;
constexpr const char* kModelFormat = "locoid-model";
constexpr std::int64_t kDataFileVersion = 1;

[[noreturn]] void fail(const fs::path& file,
                       const std::string& where,
                       const std::string& problem,
                       const std::string& hint = {}) {
  throw FileError(file, where, problem, hint);
}

std::string str(Eigen::Index k) { return std::to_string(k); }

// Shapes as they are on disk (numpy's notation).
std::string pair_text(Eigen::Index first, Eigen::Index second) {
  // Appending (not "(" + std::string&&) sidesteps a GCC 12 -Wrestrict false positive.
  std::string text = "(";
  text += str(first);
  text += ", ";
  text += str(second);
  text += ")";
  return text;
}
std::string matrix_shape(const Eigen::MatrixXd& matrix) {
  return pair_text(matrix.rows(), matrix.cols());
}

std::string non_finite_text(double value) { return std::isnan(value) ? "NaN" : "Inf"; }

void check_finite_matrix(const fs::path& file,
                         const std::string& where,
                         const Eigen::MatrixXd& matrix) {
  for (Eigen::Index i = 0; i < matrix.rows(); ++i)
    for (Eigen::Index j = 0; j < matrix.cols(); ++j)
      if (!std::isfinite(matrix(i, j)))
        fail(file,
             where,
             "expected finite values, found " + non_finite_text(matrix(i, j)) + " at [" + str(i) +
                 ", " + str(j) + "]");
}

void check_finite_vector(const fs::path& file,
                         const std::string& where,
                         const Eigen::VectorXd& vector) {
  for (Eigen::Index i = 0; i < vector.size(); ++i)
    if (!std::isfinite(vector(i)))
      fail(file,
           where,
           "expected finite values, found " + non_finite_text(vector(i)) + " at [" + str(i) + "]");
}

// A, B, C, D against n, m, p; `group` is "/truth" or "/model", `m_from`/`p_from` say where m
// and p came from.
void check_model_shapes(const fs::path& file,
                        const std::string& group,
                        const StateSpaceModel& model,
                        Eigen::Index m,
                        Eigen::Index p,
                        const std::string& m_from,
                        const std::string& p_from) {
  const Eigen::Index n = model.A.rows();
  const std::string hint =
      "A is (n, n), B (n, m), C (p, n), D (p, m); an output-only model has B "
      "of shape (n, 0) and D of shape (p, 0)";
  if (model.A.cols() != n)
    fail(file,
         group + "/A",
         "expected a square (n, n) array, found shape " + matrix_shape(model.A),
         hint);
  const auto expect = [&](const char* name,
                          const Eigen::MatrixXd& M,
                          const char* symbols,
                          Eigen::Index rows,
                          Eigen::Index cols,
                          const std::string& from) {
    if (M.rows() != rows || M.cols() != cols)
      fail(file,
           group + "/" + name,
           std::string("expected shape ") + symbols + " = (" + str(rows) + ", " + str(cols) +
               ") (" + from + "), found " + matrix_shape(M),
           hint);
  };
  const std::string n_from = "n from " + group + "/A";
  expect("B", model.B, "(n, m)", n, m, n_from + ", m from " + m_from);
  expect("C", model.C, "(p, n)", p, n, "p from " + p_from + ", " + n_from);
  expect("D", model.D, "(p, m)", p, m, "p from " + p_from + ", m from " + m_from);
  check_finite_matrix(file, group + "/A", model.A);
  check_finite_matrix(file, group + "/B", model.B);
  check_finite_matrix(file, group + "/C", model.C);
  check_finite_matrix(file, group + "/D", model.D);
}

void check_attribute_names(const fs::path& file, const std::string& where, const Attributes& a) {
  for (const auto& entry : a)
    if (entry.first.empty())
      fail(file, where, "an attribute has an empty name", "give every attribute a name");
}

// Everything a dataset file promises beyond single arrays; used after reading and before writing.
void validate_dataset(const fs::path& file, const DatasetFile& dataset) {
  const std::size_t count = dataset.experiments.size();
  if (count == 0)
    fail(file,
         "/experiments",
         "expected at least one experiment (/experiments/000), found none",
         "each experiment is a group holding u (N, m) and y (N, p)");
  if (!dataset.x0.empty() && dataset.x0.size() != count)
    fail(file,
         "/experiments",
         "expected one x0 entry per experiment (" + std::to_string(count) + ") or none, found " +
             std::to_string(dataset.x0.size()),
         "DatasetFile::x0 is indexed like experiments; use std::nullopt for an experiment without "
         "x0");
  const Eigen::Index m = dataset.experiments[0].u.rows(), p = dataset.experiments[0].y.rows();
  for (std::size_t j = 0; j < count; ++j) {
    const Experiment& e = dataset.experiments[j];
    const std::string where = "/experiments/" + index_name(j);
    detail::check_experiment_shapes(file, j, e.u.cols(), e.u.rows(), e.y.cols(), e.y.rows(), m, p);
    detail::check_finite_samples(file, where + "/u", e.u);
    detail::check_finite_samples(file, where + "/y", e.y);
  }
  Eigen::Index n = -1;
  std::string n_from;
  if (dataset.truth) {
    check_model_shapes(
        file, "/truth", *dataset.truth, m, p, "/experiments/000/u", "/experiments/000/y");
    n = dataset.truth->A.rows();
    n_from = "/truth/A";
  }
  for (std::size_t j = 0; j < dataset.x0.size(); ++j) {
    if (!dataset.x0[j]) continue;
    const std::string where = "/experiments/" + index_name(j) + "/x0";
    const Eigen::VectorXd& x0 = *dataset.x0[j];
    if (n < 0) {
      n = x0.size();
      n_from = where;
    } else if (x0.size() != n) {
      fail(file,
           where,
           "expected shape (" + str(n) + ",) (n, as in " + n_from + "), found (" + str(x0.size()) +
               ",)",
           "x0 holds one entry per state");
    }
    check_finite_vector(file, where, x0);
  }
  if (dataset.dt && !(std::isfinite(*dataset.dt) && *dataset.dt > 0))
    fail(file,
         "attribute \"dt\" of /",
         "expected a positive sampling time in seconds, found " + std::to_string(*dataset.dt));
  check_attribute_names(file, "/truth", dataset.truth_attributes);
}

void validate_model(const fs::path& file, const ModelFile& model) {
  const StateSpaceModel& M = model.model;
  if (M.C.rows() == 0)
    fail(file,
         "/model/C",
         "expected at least one output row, found shape " + matrix_shape(M.C),
         "C is (p, n) with p >= 1");
  check_model_shapes(file, "/model", M, M.B.cols(), M.C.rows(), "/model/B", "/model/C");
  const Eigen::Index n = M.A.rows(), m = M.B.cols(), p = M.C.rows();
  for (std::size_t j = 0; j < model.x0.size(); ++j) {
    const std::string where = "/model/x0/" + index_name(j);
    if (model.x0[j].size() != n)
      fail(file,
           where,
           "expected shape (" + str(n) + ",) (n, as in /model/A), found (" +
               str(model.x0[j].size()) + ",)",
           "x0 holds one entry per state");
    check_finite_vector(file, where, model.x0[j]);
  }
  check_finite_vector(file, "/model/singular_values", model.singular_values);
  for (Eigen::Index i = 0; i < model.singular_values.size(); ++i)
    if (model.singular_values(i) < 0)
      fail(file,
           "/model/singular_values",
           "expected non-negative values, found " + std::to_string(model.singular_values(i)) +
               " at [" + str(i) + "]");
  if (model.implementation.empty())
    fail(file,
         "attribute \"implementation\" of /",
         "expected the name of the implementation, found an empty string");
  if (!(std::isfinite(model.seconds) && model.seconds >= 0))
    fail(file,
         "attribute \"seconds\" of /",
         "expected a non-negative wall time in seconds, found " + std::to_string(model.seconds));
  const OperatingPoint& op = model.operating_point;
  if (op.u_mean.size() != 0 && op.u_mean.size() != m)
    fail(file,
         "/model/operating_point/u_mean",
         "expected shape (" + str(m) + ",) (m, as in /model/B), found (" + str(op.u_mean.size()) +
             ",)",
         "one mean per input; leave it out if no mean was removed");
  if (op.y_mean.size() != 0 && op.y_mean.size() != p)
    fail(file,
         "/model/operating_point/y_mean",
         "expected shape (" + str(p) + ",) (p, as in /model/C), found (" + str(op.y_mean.size()) +
             ",)",
         "one mean per output; leave it out if no mean was removed");
  check_finite_vector(file, "/model/operating_point/u_mean", op.u_mean);
  check_finite_vector(file, "/model/operating_point/y_mean", op.y_mean);
  check_attribute_names(file, "/model", model.attributes);
}

StateSpaceModel read_state_space(const Hdf5Node& group) {
  StateSpaceModel model;
  model.A = detail::read_matrix(group, "A", "(n, n)");
  model.B = detail::read_matrix(group, "B", "(n, m)");
  model.C = detail::read_matrix(group, "C", "(p, n)");
  model.D = detail::read_matrix(group, "D", "(p, m)");
  return model;
}

void write_state_space(const Hdf5Node& group, const StateSpaceModel& model) {
  detail::write_matrix(group, "A", model.A);
  detail::write_matrix(group, "B", model.B);
  detail::write_matrix(group, "C", model.C);
  detail::write_matrix(group, "D", model.D);
}

void write_header(const Hdf5Node& root, const char* format) {
  detail::write_attribute(root, "format", std::string(format));
  detail::write_attribute(root, "version", kDataFileVersion);
}

}  // namespace

DatasetFile read_dataset(const fs::path& file) {
  const Hdf5Node root = detail::open_file_for_reading(file, "a locoid dataset file");
  detail::check_format(root, kDatasetFormat, kDataFileVersion);
  DatasetFile dataset;
  dataset.dt = detail::read_number_attribute(root, "dt");
  {
    const Hdf5Node experiments = detail::open_group(
        root, "experiments", "a dataset file holds /experiments/000/u and /experiments/000/y");
    for (const std::string& name : detail::indexed_members(experiments, "experiment")) {
      const Hdf5Node group = detail::open_group(experiments, name);
      Experiment e;
      e.u = detail::read_samples(group, "u", "(N, m)");
      e.y = detail::read_samples(group, "y", "(N, p)");
      dataset.experiments.push_back(std::move(e));
      if (detail::has_member(group, "x0"))
        dataset.x0.emplace_back(detail::read_vector(group, "x0", "(n,)"));
      else
        dataset.x0.emplace_back(std::nullopt);
    }
  }
  if (const std::optional<Hdf5Node> truth = detail::open_optional_group(root, "truth")) {
    dataset.truth = read_state_space(*truth);
    dataset.truth_attributes = detail::read_attributes(*truth);
  }
  validate_dataset(file, dataset);
  return dataset;
}

std::optional<StateSpaceModel> read_truth(const fs::path& file, Eigen::Index m, Eigen::Index p) {
  const Hdf5Node root = detail::open_file_for_reading(file, "a locoid dataset file");
  detail::check_format(root, kDatasetFormat, kDataFileVersion);
  const std::optional<Hdf5Node> group = detail::open_optional_group(root, "truth");
  if (!group) return std::nullopt;
  StateSpaceModel truth = read_state_space(*group);
  check_model_shapes(file, "/truth", truth, m, p, "/experiments/000/u", "/experiments/000/y");
  return truth;
}

void write_dataset(const fs::path& file, const DatasetFile& dataset) {
  validate_dataset(file, dataset);
  detail::write_atomically(file, [&dataset](const Hdf5Node& root) {
    write_header(root, kDatasetFormat);
    if (dataset.dt) detail::write_attribute(root, "dt", *dataset.dt);
    const Hdf5Node experiments = detail::create_group(root, "experiments");
    for (std::size_t j = 0; j < dataset.experiments.size(); ++j) {
      const Hdf5Node group = detail::create_group(experiments, index_name(j));
      detail::write_samples(group, "u", dataset.experiments[j].u);
      detail::write_samples(group, "y", dataset.experiments[j].y);
      if (j < dataset.x0.size() && dataset.x0[j]) detail::write_vector(group, "x0", *dataset.x0[j]);
    }
    if (dataset.truth) {
      const Hdf5Node truth = detail::create_group(root, "truth");
      write_state_space(truth, *dataset.truth);
      detail::write_attributes(truth, dataset.truth_attributes);
    }
  });
}

void write_dataset_by_experiment(const fs::path& file,
                                 const DatasetFile& header,
                                 std::size_t count,
                                 const std::function<ExperimentRecord(std::size_t)>& make,
                                 Eigen::Index chunk_rows,
                                 int gzip_level) {
  if (gzip_level < 0 || gzip_level > 9)
    throw std::invalid_argument("write_dataset_by_experiment: gzip_level " +
                                std::to_string(gzip_level) + " outside 0..9 (bug in the caller)");
  if (count == 0)
    fail(file,
         "/experiments",
         "expected at least one experiment (/experiments/000), found none",
         "each experiment is a group holding u (N, m) and y (N, p)");
  detail::write_atomically(file, [&](const Hdf5Node& root) {
    write_header(root, kDatasetFormat);
    if (header.dt) detail::write_attribute(root, "dt", *header.dt);
    const Hdf5Node experiments = detail::create_group(root, "experiments");
    Eigen::Index m = 0, p = 0;
    for (std::size_t j = 0; j < count; ++j) {
      ExperimentRecord record = make(j);
      const Experiment& e = record.experiment;
      if (j == 0) {
        m = e.u.rows();
        p = e.y.rows();
      }
      detail::check_experiment_shapes(
          file, j, e.u.cols(), e.u.rows(), e.y.cols(), e.y.rows(), m, p);
      // The contract's other checks (finite values, x0 and truth shapes) on this experiment.
      DatasetFile one{{}, {std::move(record.x0)}, header.dt, header.truth, header.truth_attributes};
      one.experiments.push_back(std::move(record.experiment));
      validate_dataset(file, one);
      const Hdf5Node group = detail::create_group(experiments, index_name(j));
      for (const auto& [name, samples] :
           {std::pair{"u", &one.experiments[0].u}, std::pair{"y", &one.experiments[0].y}}) {
        const detail::SampleArray array = detail::create_samples(
            group, name, samples->cols(), samples->rows(), chunk_rows, gzip_level);
        detail::write_sample_rows(group, name, array, 0, *samples);
      }
      if (one.x0[0]) detail::write_vector(group, "x0", *one.x0[0]);
    }
    if (header.truth) {
      const Hdf5Node truth = detail::create_group(root, "truth");
      write_state_space(truth, *header.truth);
      detail::write_attributes(truth, header.truth_attributes);
    }
  });
}

ModelFile read_model(const fs::path& file) {
  const Hdf5Node root = detail::open_file_for_reading(file, "a locoid model file");
  detail::check_format(root, kModelFormat, kDataFileVersion);
  ModelFile model;
  model.implementation = detail::read_string_attribute(
      root, "implementation", "name the program that identified the model, e.g. 'n4sid-py'");
  const std::optional<double> seconds = detail::read_number_attribute(root, "seconds");
  if (!seconds)
    fail(file,
         "attribute \"seconds\" of /",
         "missing; expected the identification wall time in seconds",
         "set f.attrs['seconds'] = elapsed");
  model.seconds = *seconds;
  const Hdf5Node group = detail::open_group(
      root, "model", "a model file holds /model/A, /model/B, /model/C, /model/D");
  model.model = read_state_space(group);
  if (const std::optional<Hdf5Node> x0 = detail::open_optional_group(group, "x0"))
    for (const std::string& name : detail::indexed_members(*x0, "experiment"))
      model.x0.push_back(detail::read_vector(*x0, name, "(n,)"));
  if (detail::has_member(group, "singular_values"))
    model.singular_values = detail::read_vector(group, "singular_values", "(k,)");
  if (const std::optional<Hdf5Node> op = detail::open_optional_group(group, "operating_point")) {
    if (detail::has_member(*op, "u_mean"))
      model.operating_point.u_mean = detail::read_vector(*op, "u_mean", "(m,)");
    if (detail::has_member(*op, "y_mean"))
      model.operating_point.y_mean = detail::read_vector(*op, "y_mean", "(p,)");
  }
  model.attributes = detail::read_attributes(group);
  validate_model(file, model);
  return model;
}

void write_model(const fs::path& file, const ModelFile& model) {
  validate_model(file, model);
  detail::write_atomically(file, [&model](const Hdf5Node& root) {
    write_header(root, kModelFormat);
    detail::write_attribute(root, "implementation", model.implementation);
    detail::write_attribute(root, "seconds", model.seconds);
    const Hdf5Node group = detail::create_group(root, "model");
    write_state_space(group, model.model);
    {
      const Hdf5Node x0 = detail::create_group(group, "x0");
      for (std::size_t j = 0; j < model.x0.size(); ++j)
        detail::write_vector(x0, index_name(j), model.x0[j]);
    }
    detail::write_vector(group, "singular_values", model.singular_values);
    const OperatingPoint& op = model.operating_point;
    if (op.u_mean.size() > 0 || op.y_mean.size() > 0) {
      const Hdf5Node group_op = detail::create_group(group, "operating_point");
      if (op.u_mean.size() > 0) detail::write_vector(group_op, "u_mean", op.u_mean);
      if (op.y_mean.size() > 0) detail::write_vector(group_op, "y_mean", op.y_mean);
    }
    detail::write_attributes(group, model.attributes);
  });
}

}  // namespace locoid::io
