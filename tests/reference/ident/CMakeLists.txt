add_executable(ident_tests
  chunked_identify_test.cpp
  communicator_test.cpp
  daisy_cd_player_test.cpp
  decompositions_test.cpp
  identify_checks_test.cpp
  identify_exact_test.cpp
  identify_noise_test.cpp
  lapack_test.cpp
  least_distance_test.cpp
  order_validation_test.cpp
  near_minimum_test.cpp
  output_gram_test.cpp
  order_selection_test.cpp
  output_only_test.cpp
  r_factor_test.cpp
  stability_test.cpp
)
target_link_libraries(ident_tests PRIVATE
  locoid::ident locoid::io locoid::synthetic locoid::metrics
  locoid_test_support)
target_compile_definitions(ident_tests PRIVATE LOCOID_DATA_DIR="${LOCOID_DATA_DIR}")
# Fixed rapidcheck seed: a failure prints this seed and the shrunk case and reproduces exactly.
gtest_discover_tests(ident_tests PROPERTIES ENVIRONMENT "RC_PARAMS=seed=20261213 max_success=60")
