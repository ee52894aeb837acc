#include "reference/io/dataset_checks.hpp"

#include <cmath>

#include "reference/io/file_error.hpp"
#include "reference/io/hdf5_detail.hpp"

namespace locoid::io::detail {
namespace {

std::string str(Eigen::Index k) { return std::to_string(k); }

// (N, channels), as numpy prints the shape on disk.
std::string samples_shape(Eigen::Index samples, Eigen::Index channels) {
  std::string text = "(";  // appending sidesteps a GCC 12 -Wrestrict false positive
  text += str(samples);
  text += ", ";
  text += str(channels);
  text += ")";
  return text;
}

}  // namespace

void check_experiment_shapes(const std::filesystem::path& file,
                             std::size_t j,
                             Eigen::Index u_samples,
                             Eigen::Index m,
                             Eigen::Index y_samples,
                             Eigen::Index p,
                             Eigen::Index m0,
                             Eigen::Index p0) {
  const std::string where = "/experiments/" + index_name(j);
  const std::string u_shape = samples_shape(u_samples, m), y_shape = samples_shape(y_samples, p);
  if (p == 0)
    throw FileError(file,
                    where + "/y",
                    "expected at least one output column, found shape " + y_shape,
                    "y is (N, p) with p >= 1");
  if (y_samples == 0)
    throw FileError(file,
                    where + "/y",
                    "expected at least one sample (row), found shape " + y_shape,
                    "y is (N, p): one row per sample");
  if (u_samples != y_samples)
    throw FileError(
        file,
        where + "/u",
        "expected " + str(y_samples) + " rows (N, one per sample, as in " + where +
            "/y), found shape " + u_shape,
        "u is (N, m) and y is (N, p) with the same N; without inputs u has shape (N, 0)");
  if (m != m0)
    throw FileError(
        file,
        where + "/u",
        "expected " + str(m0) + " columns (m, as in /experiments/000/u), found shape " + u_shape,
        "every experiment has the same inputs");
  if (p != p0)
    throw FileError(
        file,
        where + "/y",
        "expected " + str(p0) + " columns (p, as in /experiments/000/y), found shape " + y_shape,
        "every experiment has the same outputs");
}

void check_finite_samples(const std::filesystem::path& file,
                          const std::string& where,
                          const Eigen::Ref<const Eigen::MatrixXd>& samples,
                          Eigen::Index first) {
  if (samples.allFinite()) return;  // the common case, vectorized
  // Entry [t, k] on disk is sample t, channel k (channels x N in memory).
  for (Eigen::Index t = 0; t < samples.cols(); ++t)
    for (Eigen::Index k = 0; k < samples.rows(); ++k)
      if (const double v = samples(k, t); !std::isfinite(v))
        throw FileError(file,
                        where,
                        std::string("expected finite values, found ") +
                            (std::isnan(v) ? "NaN" : "Inf") + " at [" + str(first + t) + ", " +
                            str(k) + "] (sample " + str(first + t) + ", channel " + str(k) + ")",
                        "remove or interpolate missing samples before writing");
}

}  // namespace locoid::io::detail
