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

# h5py interop: Python (h5py) writes datasets that C++ reads and checks, and reads model files
# that C++ wrote (hdf5_interop.py drives hdf5_interop). Skipped (exit 77) without h5py.
add_executable(hdf5_interop hdf5_interop.cpp)
target_link_libraries(hdf5_interop PRIVATE locoid::io locoid_warnings)
find_program(LOCOID_H5PY_PYTHON python3 PATHS /usr/bin NO_DEFAULT_PATH)
if(LOCOID_H5PY_PYTHON)
  foreach(direction dataset model)
    add_test(NAME hdf5.interop.h5py_${direction}
             COMMAND ${LOCOID_H5PY_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/hdf5_interop.py ${direction}
                     --exe $<TARGET_FILE:hdf5_interop>
                     --dir ${CMAKE_CURRENT_BINARY_DIR}/hdf5_interop_${direction})
    set_tests_properties(hdf5.interop.h5py_${direction} PROPERTIES SKIP_RETURN_CODE 77)
  endforeach()
endif()
