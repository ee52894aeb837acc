# Tests mirror the source tree; one GoogleTest executable per folder, registered with ctest.
# Tests that read ../shared/data find it through LOCOID_DATA_DIR (they skip when it is absent).
set(LOCOID_DATA_DIR "${PROJECT_SOURCE_DIR}/../shared/data" CACHE PATH "Real recordings (BVH, DaISy)")
# What every test executable links: GoogleTest's main, rapidcheck's GoogleTest integration, the
# warnings, and (with LOCOID_PRECOMPILED_HEADERS) the two frameworks' headers precompiled.
add_library(locoid_test_support INTERFACE)
target_link_libraries(locoid_test_support INTERFACE GTest::gtest_main rapidcheck_gtest locoid_warnings)
if(LOCOID_PRECOMPILED_HEADERS)
  target_precompile_headers(locoid_test_support INTERFACE <gtest/gtest.h> <rapidcheck.h>
                            <rapidcheck/gtest.h>)
endif()

add_subdirectory(reference/ident)
add_subdirectory(reference/rotation)
add_subdirectory(reference/skeleton)
add_subdirectory(reference/io)
add_subdirectory(reference/locomotion)
add_subdirectory(synthetic)
add_subdirectory(metrics)
add_subdirectory(suite)
add_subdirectory(app)
add_subdirectory(cli)
add_subdirectory(peers)
add_subdirectory(reports)
add_subdirectory(python)
if(LOCOID_MPI)
  add_subdirectory(mpi)
endif()
