# HDF5 tests
add_executable(hdf5_tests
  hdf5_round_trip_test.cpp
  hdf5_test_support.hpp
  hdf5_validation_test.cpp
)
# hdf5::hdf5 too: the tests build malformed files with the HDF5 C API.
target_link_libraries(hdf5_tests PRIVATE locoid::io hdf5::hdf5 GTest::gtest_main locoid_warnings)
# The prefix lets `ctest -R hdf5` select them (test names are case-sensitive).
gtest_discover_tests(hdf5_tests TEST_PREFIX "hdf5.")
