# tests/reference/locomotion: one GoogleTest executable for reference/locomotion, a file per
# source file: the low-pass filter, the gait signals, learning, synthesis, the baselines and the
# path model. The learning tests also read the Bandai captures (skipped when absent).
add_executable(locomotion_tests
  baselines_test.cpp
  capture_test.cpp
  cascade_test.cpp
  contacts_test.cpp
  foot_lock_test.cpp
  gait_oscillator_test.cpp
  gait_signals_test.cpp
  learn_ranks_test.cpp
  sub_model_identification_test.cpp
  leg_kinematics_test.cpp
  locomotion_model_test.cpp
  lowpass_test.cpp
  path_test.cpp
  pelvis_drive_test.cpp
  principal_outputs_test.cpp
  synthesis_test.cpp
  speed_law_test.cpp
  synthesize_test.cpp
  training_feet_test.cpp
  tuning_test.cpp
  turn_response_test.cpp
  walk_check_test.cpp
  walking_part_test.cpp
  warmup_past_test.cpp
  zigzag_test.cpp
)
target_link_libraries(locomotion_tests PRIVATE
  locoid::locomotion locoid::io locoid::synthetic locoid::metrics
  locoid_test_support)
target_compile_definitions(locomotion_tests PRIVATE LOCOID_DATA_DIR="${LOCOID_DATA_DIR}")
# Under the sanitizers: a tenth of rapidcheck's 100 cases (each case synthesizes whole walks, each
# walk probed first, speed_law.hpp; the causality property's 25 cases took 83 s; the step is for
# memory errors, which every case's code paths show in one case, and the Release step runs all
# 100 for the property itself), and the whole executable as one test: one process per test
# re-learned its file's model in every test (about 10 s each under ASan; the 118 tests took 452 s
# of CPU as 118 processes, 186 s as one).
if(LOCOID_SANITIZE)
  add_test(NAME locomotion.all COMMAND locomotion_tests)
  set_tests_properties(locomotion.all PROPERTIES
                       ENVIRONMENT "RC_PARAMS=seed=20241213 max_success=10"
                       COST 100000  # started first: it is the step's longest test
                       TIMEOUT 1200)
else()
  gtest_discover_tests(locomotion_tests TEST_PREFIX "locomotion."
                       PROPERTIES ENVIRONMENT "RC_PARAMS=seed=20241213")
endif()
