# Google Benchmark executables (results: reports/bench/<host>-<date>.json, see README.md).
add_executable(identify_benchmark identify_benchmark.cpp)
# LAPACK::LAPACK is OpenBLAS here (BLA_VENDOR); linked directly for openblas_get_num_threads().
target_link_libraries(identify_benchmark PRIVATE
  locoid::ident locoid::synthetic benchmark::benchmark LAPACK::LAPACK Threads::Threads locoid_warnings)
