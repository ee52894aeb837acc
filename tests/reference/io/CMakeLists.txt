# tests/reference/io: one GoogleTest executable for reference/io: HDF5 dataset and model files
# (round trips, malformed files built with the HDF5 C API, atomic writes), BVH (hand-written and
# malformed text, the fuzzer's regression inputs in bvh_regressions/, the real captures in
# LOCOID_DATA_DIR/mocap, skipped when absent), the walking-path JSON, the DaISy readers and the
# locomotion-model file.
add_executable(io_tests
  bvh_data_test.cpp
  bvh_test.cpp
  dataset_reader_test.cpp
  daisy_test.cpp
  hdf5_round_trip_test.cpp
  hdf5_test_support.hpp
  hdf5_validation_test.cpp
  locomotion_model_file_test.cpp
  path_json_test.cpp
)
# locoid_hdf5 for the malformed files; locomotion and synthetic for the model file's test model.
target_link_libraries(io_tests PRIVATE
  locoid::io locoid::locomotion locoid::synthetic locoid_hdf5
  locoid_test_support)
target_compile_definitions(io_tests PRIVATE
  LOCOID_DATA_DIR="${LOCOID_DATA_DIR}"
  LOCOID_BVH_REGRESSIONS="${CMAKE_CURRENT_SOURCE_DIR}/bvh_regressions")
# The prefix lets `ctest -R io\\.` select them; a failing property prints its seed and shrunk case.
gtest_discover_tests(io_tests TEST_PREFIX "io."
                     PROPERTIES ENVIRONMENT "RC_PARAMS=seed=20240603 max_success=200")

# h5py interop: Python (h5py) writes datasets that C++ reads and checks, and reads model files
# that C++ wrote (hdf5_interop.py drives the helper program hdf5_interop, not a test executable).
# Skipped (exit 77) without h5py.
add_executable(hdf5_interop hdf5_interop.cpp)
target_link_libraries(hdf5_interop PRIVATE locoid::io locoid_warnings)
find_program(LOCOID_H5PY_PYTHON python3 PATHS /usr/bin NO_DEFAULT_PATH)
if(LOCOID_H5PY_PYTHON)
  foreach(direction dataset model)
    add_test(NAME io.h5py_interop.${direction}
             COMMAND ${LOCOID_H5PY_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/hdf5_interop.py ${direction}
                     --exe $<TARGET_FILE:hdf5_interop>
                     --dir ${CMAKE_CURRENT_BINARY_DIR}/hdf5_interop_${direction})
    set_tests_properties(io.h5py_interop.${direction} PROPERTIES SKIP_RETURN_CODE 77)
  endforeach()
endif()
