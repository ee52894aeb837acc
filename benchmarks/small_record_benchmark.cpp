/// @file
/// Single records of the DaISy kind (50 to 10 000 samples, m, p 1-8, s 2-20; issue 28), each
/// identified by locoid and by SLICOT (IB01AD + IB01BD + IB01CD, ALG = Q and ALG = C) in the same
/// run, so that the comparison is a ratio of two timings of one moment. Both get the true order
/// and the same s; the data are a random stable system at 30 dB output noise (system_data).
/// Names: BM_small_record/N:<N>/m:<m>/p:<p>/s:<s>/impl:<locoid|slicot_Q|slicot_C>.

#include <string>
#include <vector>

#include "benchmarks/bench_util.hpp"
#include "benchmarks/benchmarks.hpp"
#include "peers/slicot/slicot_ib01.hpp"
#include "reference/ident/identify.hpp"

namespace locoid::bench {
namespace {

/// One record shape: samples, inputs, outputs, block rows and the true order.
struct RecordShape {
  Eigen::Index N, m, p, s, n;
};

// The three measured records (534 and 682 samples of a SISO record at s = 20, 38
// samples at m 5, p 2, s 2), the sizes of the five DaISy records (CD player 2048 x (2, 2),
// power plant 200 x (5, 3), ball-beam and dryer 1000 x (1, 1), exchanger 4000 x (1, 1)), and the
// ends of the range (50 samples; 10 000 samples at m = p = 8).
const RecordShape kShapes[] = {{38, 5, 2, 2, 1},
                               {50, 1, 1, 4, 2},
                               {200, 5, 3, 7, 4},
                               {534, 1, 1, 20, 4},
                               {682, 1, 1, 20, 4},
                               {1000, 1, 1, 20, 4},
                               {2048, 2, 2, 15, 8},
                               {4000, 1, 1, 20, 3},
                               {10000, 8, 8, 20, 10}};

constexpr double kSnrDb = 30;

std::vector<Experiment> record(const RecordShape& r) {
  return system_data(r.n, r.m, r.p, 1, r.N, kSnrDb, 28).experiments;
}

void BM_small_record_locoid(benchmark::State& state, RecordShape shape) {
  const std::vector<Experiment> data = record(shape);
  IdentifyOptions options;
  options.order = shape.n;
  options.block_rows = shape.s;
  IdentifyResult result;
  for (auto _ : state) {
    result = identify(data, options);
    benchmark::DoNotOptimize(result.model.A.data());
  }
  state.counters["status_ok"] = result.status == IdentifyStatus::kSuccess ? 1 : 0;
  state.counters["used_gram"] = result.rfactor_used == RFactorStrategy::kGram ? 1 : 0;
  state.counters["stabilized"] = result.stability.changed ? 1 : 0;
  finish(state, 0);
}

void BM_small_record_slicot(benchmark::State& state,
                            RecordShape shape,
                            slicot::SlicotAlgorithm algorithm) {
  const std::vector<Experiment> data = record(shape);
  for (auto _ : state) {
    const slicot::SlicotResult result =
        slicot::slicot_ib01(data, shape.n, shape.s, algorithm, slicot::SlicotMethod::kMoesp);
    if (!result.ok()) {
      state.SkipWithError(("SLICOT failed: " + result.message).c_str());
      break;
    }
    benchmark::DoNotOptimize(result.model.A.data());
  }
  finish(state, 0);
}

std::string shape_name(const RecordShape& r) {
  return "BM_small_record/N:" + std::to_string(r.N) + "/m:" + std::to_string(r.m) +
         "/p:" + std::to_string(r.p) + "/s:" + std::to_string(r.s);
}

}  // namespace

void register_small_record_benchmarks(bool /*full*/) {
  for (const RecordShape& shape : kShapes) {
    const std::string name = shape_name(shape);
    benchmark::RegisterBenchmark((name + "/impl:locoid").c_str(), BM_small_record_locoid, shape)
        ->Unit(benchmark::kMillisecond)
        ->UseRealTime();
    for (const slicot::SlicotAlgorithm algorithm :
         {slicot::SlicotAlgorithm::kQr, slicot::SlicotAlgorithm::kCholesky})
      benchmark::RegisterBenchmark((name + "/impl:slicot_" + slicot::to_string(algorithm)).c_str(),
                                   BM_small_record_slicot,
                                   shape,
                                   algorithm)
          ->Unit(benchmark::kMillisecond)
          ->UseRealTime();
  }
}

}  // namespace locoid::bench
