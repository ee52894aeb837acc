# Tests mirror the source tree; one GoogleTest executable per folder, registered with ctest.
# Tests that read ../shared/data find it through LOCOID_DATA_DIR (they skip when it is absent).
set(LOCOID_DATA_DIR "${PROJECT_SOURCE_DIR}/../shared/data" CACHE PATH "Real recordings (BVH, DaISy)")
add_subdirectory(reference/ident)
add_subdirectory(reference/rotation)
add_subdirectory(reference/skeleton)
add_subdirectory(reference/io)
add_subdirectory(reference/locomotion)
add_subdirectory(synthetic)
add_subdirectory(metrics)
add_subdirectory(suite)
add_subdirectory(cli)
add_subdirectory(peers)
add_subdirectory(reports)
