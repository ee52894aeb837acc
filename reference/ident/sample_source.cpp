#include "reference/ident/sample_source.hpp"

#include <vector>

namespace locoid {

void MemorySource::read(std::size_t experiment,
                        Eigen::Index first,
                        Eigen::Index count,
                        Experiment& out) const {
  const Experiment& e = experiments_[experiment];
  // An output-only record may hold u as 0 x 0 (scoring accepts it): its chunks are 0 x count.
  if (e.u.rows() == 0)
    out.u.resize(0, count);
  else
    out.u = e.u.middleCols(first, count);
  out.y = e.y.middleCols(first, count);
}

const Experiment* MemorySource::whole(std::size_t experiment) const {
  const Experiment& e = experiments_[experiment];
  return e.u.cols() == e.y.cols() ? &e : nullptr;
}

const Experiment& read_range(const SampleSource& source,
                             std::size_t experiment,
                             Eigen::Index first,
                             Eigen::Index count,
                             Experiment& buffer) {
  if (first == 0 && count == source.samples(experiment))
    if (const Experiment* whole = source.whole(experiment)) return *whole;
  source.read(experiment, first, count, buffer);
  return buffer;
}

std::vector<Experiment> read_all(const SampleSource& source) {
  std::vector<Experiment> out(source.experiments());
  for (std::size_t j = 0; j < out.size(); ++j) source.read(j, 0, source.samples(j), out[j]);
  return out;
}

}  // namespace locoid
