# tests/cli: end-to-end runs of the `locoid` executable (shell scripts; h5py via Debian's
# /usr/bin/python3). The option parsing and the commands' work are tested in tests/app, the
# suite engine in tests/suite.

foreach(script acceptance malformed_inputs h5py_roundtrip h5py_foreign_attributes external_impl locomotion_cli
    suite_baseline suite_judge suite_verdicts learn_short_trials chunked_files blas_threads)
  add_test(NAME cli.${script}
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/${script}.sh $<TARGET_FILE:locoid>)
  set_tests_properties(cli.${script} PROPERTIES TIMEOUT 300 ENVIRONMENT OPENBLAS_NUM_THREADS=1
                       SKIP_RETURN_CODE 77)
endforeach()
# `locoid synth walk`: BVH parses back, sidecar matches, bad inputs (tests/cli/synth_walk.sh).
add_test(NAME cli.synth_walk COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/synth_walk.sh $<TARGET_FILE:locoid>)
set_tests_properties(cli.synth_walk PROPERTIES TIMEOUT 300 ENVIRONMENT OPENBLAS_NUM_THREADS=1)
