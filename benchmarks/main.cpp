/// @file
/// The suite's one executable: registers every group (benchmarks.hpp), records the thread setup,
/// the load and the DGEMM reference rate in the JSON context. See README.md for how to run it.

#include <benchmark/benchmark.h>
#include <malloc.h>

#include <cstdlib>
#include <string>

#include "benchmarks/bench_util.hpp"
#include "benchmarks/benchmarks.hpp"
#include "reference/ident/blas_threads.hpp"

int main(int argc, char** argv) {
  // Fixed mmap threshold: every block above 128 KiB is mmapped and returned to the system on
  // free (glibc otherwise raises the threshold after the first big free and keeps the memory),
  // so VmHWM - VmRSS measures what one benchmark allocates.
  mallopt(M_MMAP_THRESHOLD, 128 * 1024);
  mallopt(M_TRIM_THRESHOLD, 128 * 1024);
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  namespace lb = locoid::bench;
  const bool full = lb::full_suite();
  lb::register_r_factor_benchmarks(full);
  lb::register_stage_benchmarks(full);
  lb::register_identify_benchmarks(full);
  lb::register_slicot_benchmarks(full);
  lb::register_scaling_benchmarks(full);
  lb::register_small_record_benchmarks(full);
  const char* threads = std::getenv("OPENBLAS_NUM_THREADS");
  benchmark::AddCustomContext("OPENBLAS_NUM_THREADS", threads ? threads : "unset");
  benchmark::AddCustomContext("openblas_get_num_threads", std::to_string(locoid::blas_threads()));
  benchmark::AddCustomContext("rfactor_threads",
                              "BM_r_factor*: in the name (threads:k); identify(): 1");
  benchmark::AddCustomContext("LOCOID_BENCH_FULL", full ? "1" : "0");
  benchmark::AddCustomContext("LOCOID_BENCH_1E8", lb::env_flag("LOCOID_BENCH_1E8") ? "1" : "0");
  benchmark::AddCustomContext("load1_at_start", std::to_string(lb::load_average()));
  benchmark::AddCustomContext("dgemm_gflops_startup", std::to_string(lb::dgemm_gflops()));
  benchmark::AddCustomContext("peak_memory",
                              "peak_extra_MiB = VmHWM during the benchmark - VmRSS before it "
                              "(VmHWM reset through /proc/self/clear_refs), input data excluded");
  benchmark::RunSpecifiedBenchmarks();
  benchmark::AddCustomContext("load1_at_end", std::to_string(lb::load_average()));
  benchmark::Shutdown();
  return 0;
}
