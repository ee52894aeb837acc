# tests/cli: end-to-end runs of the `locoid` executable (shell scripts; h5py via Debian's
# /usr/bin/python3). The option parsing and the commands' work are tested in tests/app, the
# suite engine in tests/suite.

# Random option combinations through the `locoid` executable (command_options_property_test.cpp):
# every case is a process, so few of them; a failing case prints its seed and shrunk arguments.
add_executable(cli_option_property_tests command_options_property_test.cpp)
target_link_libraries(cli_option_property_tests PRIVATE locoid_test_support)
target_compile_definitions(cli_option_property_tests PRIVATE
                           LOCOID_EXECUTABLE="$<TARGET_FILE:locoid>")
add_dependencies(cli_option_property_tests locoid)
gtest_discover_tests(cli_option_property_tests TEST_PREFIX "cli."
                     PROPERTIES ENVIRONMENT "RC_PARAMS=seed=20261228"
                     TIMEOUT 900)

foreach(script acceptance malformed_inputs h5py_roundtrip h5py_foreign_attributes external_impl locomotion_cli
    suite_baseline suite_judge suite_verdicts learn_short_trials chunked_files blas_threads
    progress_on_terminal)
  add_test(NAME cli.${script}
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/${script}.sh $<TARGET_FILE:locoid>)
  set_tests_properties(cli.${script} PROPERTIES TIMEOUT 300 ENVIRONMENT OPENBLAS_NUM_THREADS=1
                       SKIP_RETURN_CODE 77)
endforeach()
# `locoid synth walk`: BVH parses back, sidecar matches, bad inputs (tests/cli/synth_walk.sh).
add_test(NAME cli.synth_walk COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/synth_walk.sh $<TARGET_FILE:locoid>)
set_tests_properties(cli.synth_walk PROPERTIES TIMEOUT 300 ENVIRONMENT OPENBLAS_NUM_THREADS=1)

# cli/progress: the progress line's text, estimate and erasing, written to a memory stream.
add_executable(cli_tests progress_test.cpp)
target_link_libraries(cli_tests PRIVATE locoid_cli locoid_test_support)
gtest_discover_tests(cli_tests TEST_PREFIX "cli.")
