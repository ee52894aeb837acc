# The Google Benchmark suite: one executable, locoid_benchmarks (see README.md for how to run it
# and for the flop formulas; results: reports/bench/<host>-<date>.json).
add_executable(locoid_benchmarks
  main.cpp
  bench_util.cpp
  r_factor_benchmark.cpp
  stages_benchmark.cpp
  identify_benchmark.cpp
  slicot_benchmark.cpp
  locomotion_benchmark.cpp
  streamed_source.cpp
  scaling_benchmark.cpp
  small_record_benchmark.cpp
)
target_include_directories(locoid_benchmarks PRIVATE ${PROJECT_SOURCE_DIR})
# LAPACK::LAPACK is OpenBLAS here (BLA_VENDOR): dgemm_ (the DGEMM reference rate). SLICOT comes
# through locoid::slicot (peers/slicot).
target_link_libraries(locoid_benchmarks PRIVATE
  locoid::ident locoid::synthetic locoid::locomotion locoid::slicot benchmark::benchmark PkgConfig::LAPACKE
  LAPACK::LAPACK Threads::Threads locoid_warnings)

# The order-rule table of docs/identification.md (order_rules_table.cpp; not a benchmark: it
# prints held-out fits and the validation rule's time against the default's).
add_executable(locoid_order_rules order_rules_table.cpp)
target_include_directories(locoid_order_rules PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(locoid_order_rules PRIVATE
  locoid::ident locoid::io locoid::metrics locoid::synthetic locoid_warnings)

# SLICOT on a dataset file (slicot_file.cpp): the yardstick of `locoid identify FILE.h5` timed as
# a whole process (farm-bench), file reading included.
add_executable(locoid_slicot_file slicot_file.cpp)
target_include_directories(locoid_slicot_file PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(locoid_slicot_file PRIVATE locoid::slicot locoid::io locoid_warnings)
