# tests/app: the commands' requests and results (app/), without the command line or Python: the
# option spellings, in-memory and file requests giving the same results, checks before reading.
add_executable(app_tests
  option_values_test.cpp
  identify_score_test.cpp
  synth_test.cpp
  locomotion_test.cpp
  bvh_test.cpp
  view_test.cpp
)
target_link_libraries(app_tests PRIVATE locoid::app locoid_test_support)
gtest_discover_tests(app_tests)
