# io tests: HDF5 files (hdf5_tests.cmake) and BVH (bvh_tests.cmake).
include(hdf5_tests.cmake)
include(bvh_tests.cmake)
# The walking-path JSON file.
add_executable(path_json_tests path_json_test.cpp)
target_link_libraries(path_json_tests PRIVATE locoid::io GTest::gtest_main locoid_warnings)
gtest_discover_tests(path_json_tests)
# The DaISy data and Octave diary readers.
add_executable(daisy_tests daisy_test.cpp)
target_link_libraries(daisy_tests PRIVATE locoid::io GTest::gtest_main locoid_warnings)
gtest_discover_tests(daisy_tests)
