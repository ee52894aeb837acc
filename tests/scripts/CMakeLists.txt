# tests/scripts: the repository's scripts. fetch_data.sh against a local mirror built from the data
# folder (skipped without it); LOCOID_DATA at run time overrides LOCOID_DATA_DIR, as for every test.
add_test(NAME scripts.fetch_data
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/fetch_data_test.sh $<TARGET_FILE:locoid>
                 ${LOCOID_DATA_DIR})
# LABELS scripts: what it tests is the script and the data layout it makes; .ci/run runs it in the
# Release step and leaves it out of the sanitizer step (52 s there for no memory check of its
# own: the suite cases it runs on the fetched data run on the shared data in the other tests).
set_tests_properties(scripts.fetch_data PROPERTIES TIMEOUT 600 SKIP_RETURN_CODE 77 LABELS scripts)
