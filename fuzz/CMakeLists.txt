# libFuzzer targets (clang only). See fuzz/README.md for the one command that builds and runs them.
if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  message(FATAL_ERROR "LOCOID_FUZZ needs clang: configure with -DCMAKE_CXX_COMPILER=clang++")
endif()
# The code under test is compiled again here with coverage instrumentation (fuzzer-no-link), so
# the rest of the build keeps its own flags.
set(_fuzz_flags -fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer -g)
add_library(locoid_bvh_fuzz_code STATIC
  ${PROJECT_SOURCE_DIR}/reference/rotation/rotation.cpp
  ${PROJECT_SOURCE_DIR}/reference/rotation/euler.cpp
  ${PROJECT_SOURCE_DIR}/reference/rotation/series.cpp
  ${PROJECT_SOURCE_DIR}/reference/skeleton/skeleton.cpp
  ${PROJECT_SOURCE_DIR}/reference/skeleton/chains.cpp
  ${PROJECT_SOURCE_DIR}/reference/skeleton/canonical.cpp
  ${PROJECT_SOURCE_DIR}/reference/skeleton/motion_ops.cpp
  ${PROJECT_SOURCE_DIR}/reference/io/bvh.cpp)
target_include_directories(locoid_bvh_fuzz_code PUBLIC ${PROJECT_SOURCE_DIR})
target_compile_features(locoid_bvh_fuzz_code PUBLIC cxx_std_20)
target_compile_options(locoid_bvh_fuzz_code PUBLIC ${_fuzz_flags})
target_link_libraries(locoid_bvh_fuzz_code PUBLIC Eigen3::Eigen PRIVATE locoid_warnings)

add_executable(bvh_fuzzer bvh_fuzzer.cpp)
target_link_libraries(bvh_fuzzer PRIVATE locoid_bvh_fuzz_code locoid_warnings)
target_link_options(bvh_fuzzer PRIVATE -fsanitize=fuzzer,address,undefined)
