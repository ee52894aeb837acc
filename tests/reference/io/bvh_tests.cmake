# BVH tests: the reader/writer on hand-written and malformed text, the fuzzer's regression inputs
# (bvh_regressions/), and the 11 real captures in LOCOID_DATA_DIR/mocap (skipped when absent).
add_executable(bvh_tests bvh_test.cpp bvh_data_test.cpp)
target_link_libraries(bvh_tests PRIVATE locoid::io GTest::gtest_main rapidcheck_gtest locoid_warnings)
target_compile_definitions(bvh_tests PRIVATE
  LOCOID_DATA_DIR="${LOCOID_DATA_DIR}"
  LOCOID_BVH_REGRESSIONS="${CMAKE_CURRENT_SOURCE_DIR}/bvh_regressions")
gtest_discover_tests(bvh_tests PROPERTIES ENVIRONMENT "RC_PARAMS=seed=20240603 max_success=200")
