# Tests mirror the source tree; one GoogleTest executable per folder, registered with ctest.
# Tests that read the real data find it through LOCOID_DATA_DIR, or $LOCOID_DATA at run time
# (tests/data_dir.hpp), and skip when it is absent. Its default follows the suite's search order
# (suite/data_folder.hpp, docs/data.md): $LOCOID_DATA, ../shared/data, the fetch folder.
if(DEFINED ENV{LOCOID_DATA} AND NOT "$ENV{LOCOID_DATA}" STREQUAL "")
  set(_locoid_data_default "$ENV{LOCOID_DATA}")
elseif(IS_DIRECTORY "${PROJECT_SOURCE_DIR}/../shared/data" OR NOT DEFINED ENV{HOME})
  set(_locoid_data_default "${PROJECT_SOURCE_DIR}/../shared/data")
elseif(DEFINED ENV{XDG_DATA_HOME} AND NOT "$ENV{XDG_DATA_HOME}" STREQUAL "")
  set(_locoid_data_default "$ENV{XDG_DATA_HOME}/locoid/data")
else()
  set(_locoid_data_default "$ENV{HOME}/.local/share/locoid/data")
endif()
set(LOCOID_DATA_DIR "${_locoid_data_default}" CACHE PATH "Real recordings (BVH, DaISy)")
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
add_subdirectory(scripts)
if(LOCOID_MPI)
  add_subdirectory(mpi)
endif()
