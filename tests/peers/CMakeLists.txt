# tests/peers: the built-in SLICOT implementation against the reference.
add_executable(peers_tests slicot_identify_test.cpp)
target_link_libraries(peers_tests PRIVATE
  locoid::slicot locoid::ident locoid::io locoid::synthetic locoid::metrics
  locoid_test_support)
target_compile_definitions(peers_tests PRIVATE LOCOID_DATA_DIR="${LOCOID_DATA_DIR}")
gtest_discover_tests(peers_tests PROPERTIES ENVIRONMENT OPENBLAS_NUM_THREADS=1)
