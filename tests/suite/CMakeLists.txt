# tests/suite: unit tests of the suite engine (suite/): thresholds, case selection, the runner,
# one whole run's option checks, baselines, external and in-process implementations and the
# subprocess runner.
add_executable(suite_tests runner_test.cpp run_test.cpp baseline_test.cpp external_test.cpp
                           in_process_test.cpp summary_table_test.cpp)
target_link_libraries(suite_tests PRIVATE locoid_suite locoid_test_support)
gtest_discover_tests(suite_tests)
