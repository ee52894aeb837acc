#include "reference/io/dataset_reader.hpp"

#include <mutex>
#include <string>
#include <vector>

#include "reference/io/dataset_checks.hpp"
#include "reference/io/file_error.hpp"
#include "reference/io/hdf5_detail.hpp"

namespace locoid::io {

struct DatasetReader::Impl {
  struct Member {
    detail::Hdf5Node group;
    detail::SampleArray u, y;
  };
  detail::Hdf5Node root;
  std::vector<Member> members;
  mutable std::mutex mutex;
  mutable std::uint64_t bytes = 0;
};

DatasetReader::DatasetReader(const std::filesystem::path& file) : impl_(std::make_unique<Impl>()) {
  impl_->root = detail::open_file_for_reading(file, "a locoid dataset file");
  detail::check_format(impl_->root, detail::kDatasetFormat, detail::kDatasetVersion);
  const detail::Hdf5Node experiments = detail::open_group(
      impl_->root, "experiments", "a dataset file holds /experiments/000/u and /experiments/000/y");
  for (const std::string& name : detail::indexed_members(experiments, "experiment")) {
    Impl::Member member{detail::open_group(experiments, name), {}, {}};
    member.u = detail::open_samples(member.group, "u", "(N, m)");
    member.y = detail::open_samples(member.group, "y", "(N, p)");
    const Impl::Member& first = impl_->members.empty() ? member : impl_->members.front();
    detail::check_experiment_shapes(file,
                                    impl_->members.size(),
                                    member.u.samples,
                                    member.u.channels,
                                    member.y.samples,
                                    member.y.channels,
                                    first.u.channels,
                                    first.y.channels);
    impl_->members.push_back(std::move(member));
  }
  if (impl_->members.empty())
    throw FileError(file,
                    "/experiments",
                    "expected at least one experiment (/experiments/000), found none",
                    "each experiment is a group holding u (N, m) and y (N, p)");
}

DatasetReader::~DatasetReader() = default;

std::size_t DatasetReader::experiments() const { return impl_->members.size(); }
Eigen::Index DatasetReader::inputs() const { return impl_->members.front().u.channels; }
Eigen::Index DatasetReader::outputs() const { return impl_->members.front().y.channels; }
Eigen::Index DatasetReader::samples(std::size_t experiment) const {
  return impl_->members.at(experiment).y.samples;
}

void DatasetReader::read(std::size_t experiment,
                         Eigen::Index first,
                         Eigen::Index count,
                         Experiment& out) const {
  const Impl::Member& member = impl_->members.at(experiment);
  out.u.resize(member.u.channels, count);
  out.y.resize(member.y.channels, count);
  {
    const std::lock_guard<std::mutex> lock(impl_->mutex);
    detail::read_sample_rows(member.group, "u", member.u, first, out.u);
    detail::read_sample_rows(member.group, "y", member.y, first, out.y);
    impl_->bytes += static_cast<std::uint64_t>(out.u.size() + out.y.size()) * sizeof(double);
  }
  detail::check_finite_samples(impl_->root.file, member.group.child_path("u"), out.u, first);
  detail::check_finite_samples(impl_->root.file, member.group.child_path("y"), out.y, first);
}

std::uint64_t DatasetReader::bytes_read() const {
  const std::lock_guard<std::mutex> lock(impl_->mutex);
  return impl_->bytes;
}

}  // namespace locoid::io
