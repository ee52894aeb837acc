add_executable(skeleton_tests skeleton_test.cpp chains_test.cpp motion_ops_test.cpp)
target_link_libraries(skeleton_tests PRIVATE locoid::skeleton locoid_test_support)
gtest_discover_tests(skeleton_tests PROPERTIES ENVIRONMENT "RC_PARAMS=seed=20240603")
