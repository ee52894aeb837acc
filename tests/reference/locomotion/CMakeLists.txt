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
# Under the sanitizers a quarter of rapidcheck's 100 cases: each case synthesizes whole walks
# (the causality property took 65 s of the ASan step's 348); the Release step runs them all.
if(LOCOID_SANITIZE)
  set(locomotion_rc_params "RC_PARAMS=seed=20241213 max_success=25")
else()
  set(locomotion_rc_params "RC_PARAMS=seed=20241213")
endif()
gtest_discover_tests(locomotion_tests TEST_PREFIX "locomotion."
                     PROPERTIES ENVIRONMENT "${locomotion_rc_params}")
