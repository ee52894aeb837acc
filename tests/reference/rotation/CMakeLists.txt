add_executable(rotation_tests rotation_test.cpp euler_test.cpp series_test.cpp)
target_link_libraries(rotation_tests PRIVATE locoid::rotation locoid_test_support)
# Fixed seed: a failing property prints its seed and shrunk case; rerun with the same RC_PARAMS.
gtest_discover_tests(rotation_tests PROPERTIES ENVIRONMENT "RC_PARAMS=seed=20240603 max_success=500")
