/// @file
/// The checks of a dataset file's experiments that both readers make, the whole-file one
/// (read_dataset) and the chunked one (DatasetReader): shapes from the arrays' dimensions, and
/// finite values chunk by chunk. Internal to locoid_io.
#pragma once

#include <Eigen/Core>
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <string>

namespace locoid::io::detail {

/// The root attributes `format` and `version` of a dataset file.
constexpr const char* kDatasetFormat = "locoid-dataset";
constexpr std::int64_t kDatasetVersion = 1;

/// The (N, m) and (N, p) shapes of experiment j's u and y on disk, against experiment 0's m and
/// p. Throws FileError naming the array, the expected and the found shape, with a hint.
void check_experiment_shapes(const std::filesystem::path& file,
                             std::size_t j,
                             Eigen::Index u_samples,
                             Eigen::Index m,
                             Eigen::Index y_samples,
                             Eigen::Index p,
                             Eigen::Index m0,
                             Eigen::Index p0);

/// samples: channels x count in memory, rows first .. first + count - 1 of the (N, channels)
/// array `where`. Throws FileError naming the first non-finite entry by sample and channel.
void check_finite_samples(const std::filesystem::path& file,
                          const std::string& where,
                          const Eigen::Ref<const Eigen::MatrixXd>& samples,
                          Eigen::Index first = 0);

}  // namespace locoid::io::detail
