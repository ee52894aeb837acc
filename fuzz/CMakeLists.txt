# libFuzzer targets (clang only). See fuzz/README.md for the one command that builds and runs them.
if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  message(FATAL_ERROR "LOCOID_FUZZ needs clang: configure with -DCMAKE_CXX_COMPILER=clang++")
endif()
# The libraries under test carry the coverage instrumentation in this tree (LOCOID_FUZZ_FLAGS,
# cmake/LocoidLibrary.cmake); the fuzzer links them as every other target does.
add_executable(bvh_fuzzer bvh_fuzzer.cpp)
target_compile_options(bvh_fuzzer PRIVATE ${LOCOID_FUZZ_FLAGS})
target_link_libraries(bvh_fuzzer PRIVATE locoid::io locoid_warnings)
target_link_options(bvh_fuzzer PRIVATE -fsanitize=fuzzer,address,undefined)
# The walking-path JSON reader (path_json_fuzzer.cpp) and the HDF5 dataset and model readers on
# files built in memory from a recipe (hdf5_files_fuzzer.cpp).
add_executable(path_json_fuzzer path_json_fuzzer.cpp)
target_compile_options(path_json_fuzzer PRIVATE ${LOCOID_FUZZ_FLAGS})
target_link_libraries(path_json_fuzzer PRIVATE locoid::io locoid::locomotion locoid_warnings)
target_link_options(path_json_fuzzer PRIVATE -fsanitize=fuzzer,address,undefined)
add_executable(hdf5_files_fuzzer hdf5_files_fuzzer.cpp)
target_compile_options(hdf5_files_fuzzer PRIVATE ${LOCOID_FUZZ_FLAGS})
target_link_libraries(hdf5_files_fuzzer PRIVATE locoid::io locoid_hdf5 locoid_warnings)
target_link_options(hdf5_files_fuzzer PRIVATE -fsanitize=fuzzer,address,undefined)
