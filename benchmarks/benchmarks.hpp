/// @file
/// Registration of the suite's benchmark groups (one function per source file), called by
/// main.cpp. `full` (LOCOID_BENCH_FULL=1) adds the big sizes; see README.md.
#pragma once

namespace locoid::bench {

void register_r_factor_benchmarks(bool full);
void register_stage_benchmarks(bool full);
void register_identify_benchmarks(bool full);
void register_slicot_benchmarks(bool full);
void register_scaling_benchmarks(bool full);
void register_small_record_benchmarks(bool full);

}  // namespace locoid::bench
