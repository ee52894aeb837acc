# tests/metrics: one GoogleTest executable for metrics/. The footskate test reads two real
# captures (skipped when LOCOID_DATA_DIR has none).
add_executable(metrics_tests
  assignment_test.cpp
  chunked_score_test.cpp
  footskate_test.cpp
  model_scores_test.cpp
  motion_scores_test.cpp
  simulation_fit_test.cpp
  gait_metrics_test.cpp
  own_walk_test.cpp
)
target_link_libraries(metrics_tests PRIVATE
  locoid::metrics locoid::synthetic locoid::io
  locoid_test_support)
target_compile_definitions(metrics_tests PRIVATE LOCOID_DATA_DIR="${LOCOID_DATA_DIR}")
gtest_discover_tests(metrics_tests TEST_PREFIX "metrics." PROPERTIES ENVIRONMENT "RC_PARAMS=seed=12345")

# The measuring tool of the gait metrics (not a test): prints their table for BVH files.
add_executable(gait_metrics_tool gait_metrics_tool.cpp)
target_link_libraries(gait_metrics_tool PRIVATE locoid::metrics locoid::io locoid::locomotion
                                                locoid_warnings)
