# tests/scripts: the repository's scripts. fetch_data.sh against a local mirror built from the data
# folder (skipped without it); LOCOID_DATA at run time overrides LOCOID_DATA_DIR, as for every test.
add_test(NAME scripts.fetch_data
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/fetch_data_test.sh $<TARGET_FILE:locoid>
                 ${LOCOID_DATA_DIR})
set_tests_properties(scripts.fetch_data PROPERTIES TIMEOUT 600 SKIP_RETURN_CODE 77)
