#include "app/identify.hpp"

#include <atomic>
#include <chrono>
#include <ctime>
#include <stdexcept>
#include <string>

#include "app/option_values.hpp"
#include "reference/io/dataset_reader.hpp"
#include "reference/io/model_file_attributes.hpp"

namespace locoid::app {

void check_identify_options(const IdentifyOptions& o) {
  if (o.order > 0 && o.block_rows > 0 && o.order >= o.block_rows)
    throw std::invalid_argument(
        "--order " + std::to_string(o.order) + " must be smaller than --block-rows " +
        std::to_string(o.block_rows) + " (hint: raise --block-rows or leave it auto)");
  if (!(o.stability_margin >= 0 && o.stability_margin < 1))
    throw std::invalid_argument("--stability-margin: expected a number in [0, 1), got " +
                                std::to_string(o.stability_margin));
  if (o.threads < 1 || o.threads > 256)
    throw std::invalid_argument("--threads: expected an integer in [1, 256], got " +
                                std::to_string(o.threads) + " (hint: one per core)");
  check_chunk_samples(o.chunk_samples);
}

namespace {

// Per rank: samples read, bytes sent, wall and CPU time, gathered on rank 0 (each rank fills its
// own column of the sum).
std::vector<RankTraffic> gather_traffic(Communicator& comm,
                                        std::uint64_t bytes_read,
                                        double wall,
                                        double cpu) {
  Eigen::MatrixXd columns = Eigen::MatrixXd::Zero(4, comm.size());
  columns.col(comm.rank()) << static_cast<double>(bytes_read),
      static_cast<double>(comm.bytes_sent()), wall, cpu;
  reduce_sum(comm, columns);
  std::vector<RankTraffic> out;
  if (!comm.root()) return out;
  for (int k = 0; k < comm.size(); ++k)
    out.push_back({static_cast<std::uint64_t>(columns(0, k)),
                   static_cast<std::uint64_t>(columns(1, k)),
                   columns(2, k),
                   columns(3, k)});
  return out;
}

// Whether the data are read in one piece: a single process, and no more samples in all than one
// chunk holds (so the memory bound of --chunk-samples still holds). identify's passes over the
// data (means, correlations, B and D, the fit) each read every experiment again, and on a short
// record the cost per HDF5 read is most of the time (38 samples, m 5, p 2: 192 us chunked against
// 86 us read whole; 534 samples SISO: 345 against 245 us).
bool read_whole(const io::DatasetReader& dataset, const IdentifyOptions& options, int ranks) {
  if (ranks > 1) return false;
  Eigen::Index samples = 0;
  for (std::size_t j = 0; j < dataset.experiments(); ++j) samples += dataset.samples(j);
  return samples <= options.chunk_samples;
}

// The dataset file as identify reads it, reporting the samples read (on_samples_read).
class CountingSource final : public ForwardingSource {
 public:
  CountingSource(const SampleSource& data, const IdentifyRequest& request)
      : ForwardingSource(data), report_(request.on_samples_read) {
    for (std::size_t j = 0; j < data.experiments(); ++j)
      per_pass_ += static_cast<std::uint64_t>(data.samples(j));
  }
  void read(std::size_t j, Eigen::Index first, Eigen::Index count, Experiment& out) const override {
    ForwardingSource::read(j, first, count, out);
    report_(read_ += static_cast<std::uint64_t>(count), per_pass_);
  }

 private:
  const std::function<void(std::uint64_t, std::uint64_t)>& report_;
  std::uint64_t per_pass_ = 0;
  mutable std::atomic<std::uint64_t> read_ = 0;
};

}  // namespace

IdentifyResult run_identify(const IdentifyRequest& request) {
  SerialCommunicator one;
  return run_identify(request, one);
}

IdentifyResult run_identify(const IdentifyRequest& request, Communicator& comm) {
  const IdentifyOptions& options = request.options;
  check_identify_options(options);  // before reading anything
  double wall = 0, cpu = 0;
  // The identification alone is timed (the model file's `seconds`), not the opening of the file.
  const auto timed = [&](const auto& identify_now) {
    const auto start = std::chrono::steady_clock::now();
    const std::clock_t cpu_start = std::clock();  // this process's CPU time, all threads
    ::locoid::IdentifyResult r = identify_now();
    wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    cpu = static_cast<double>(std::clock() - cpu_start) / CLOCKS_PER_SEC;
    return r;
  };
  ::locoid::IdentifyResult result;
  std::uint64_t bytes_read = 0;
  if (const auto* file = std::get_if<std::string>(&request.dataset)) {
    // Every rank opens the file (its structure only) and reads just its share of the samples.
    const io::DatasetReader dataset(*file);
    // A small record is read whole, in moments: no progress to show.
    if (read_whole(dataset, options, comm.size())) {
      result = timed([&] { return identify(read_all(dataset), options); });
    } else if (request.on_samples_read) {
      const CountingSource counted(dataset, request);
      result = timed([&] { return identify(counted, options, comm); });
    } else {
      result = timed([&] { return identify(dataset, options, comm); });
    }
    bytes_read = dataset.bytes_read();
  } else {
    const auto& experiments = std::get<std::vector<Experiment>>(request.dataset);
    result = timed([&] {
      return comm.size() == 1 ? identify(experiments, options)
                              : identify(MemorySource(experiments), options, comm);
    });
  }
  IdentifyResult out;
  if (request.measure_traffic) out.traffic = gather_traffic(comm, bytes_read, wall, cpu);
  if (!comm.root()) return out;  // its result is incomplete (identify.hpp)
  out.status = result.status;
  out.message = result.message;
  out.warnings = result.warnings;
  out.model = io::make_model_file(result, options, wall);
  if (!request.output.empty()) io::write_model(request.output, out.model);
  return out;
}

}  // namespace locoid::app
