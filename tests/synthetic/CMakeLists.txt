add_executable(synthetic_tests
  random_system_test.cpp
  inputs_test.cpp
  experiments_test.cpp
  walker_test.cpp
)
target_link_libraries(synthetic_tests PRIVATE locoid::synthetic locoid_test_support)
gtest_discover_tests(synthetic_tests TEST_PREFIX "synthetic." PROPERTIES ENVIRONMENT "RC_PARAMS=seed=12345")
