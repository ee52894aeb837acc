# Locomotion tests: the model (signals, learning, synthesis) and its HDF5 file.
add_executable(locomotion_tests locomotion_model_test.cpp ../io/locomotion_model_file_test.cpp)
target_link_libraries(locomotion_tests PRIVATE locoid::locomotion locoid::io locoid::synthetic
                                               locoid::metrics GTest::gtest_main locoid_warnings)
target_compile_definitions(locomotion_tests PRIVATE LOCOID_DATA_DIR="${LOCOID_DATA_DIR}")
gtest_discover_tests(locomotion_tests TEST_PREFIX "locomotion."
                     PROPERTIES ENVIRONMENT "RC_PARAMS=seed=20241213")
# The path model (reference/locomotion/path.hpp).
target_sources(locomotion_tests PRIVATE path_test.cpp gait_oscillator_test.cpp foot_lock_test.cpp)
target_link_libraries(locomotion_tests PRIVATE rapidcheck_gtest)
