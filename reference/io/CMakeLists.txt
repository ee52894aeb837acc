# locoid_io: the only target that knows file formats. HDF5 files (hdf5.cmake) and BVH (bvh.cmake)
# are kept in separate lists because they are separate jobs.
add_library(locoid_io daisy.cpp)
add_library(locoid::io ALIAS locoid_io)
target_include_directories(locoid_io PUBLIC ${PROJECT_SOURCE_DIR})
target_compile_features(locoid_io PUBLIC cxx_std_20)
target_link_libraries(locoid_io PUBLIC locoid::ident Eigen3::Eigen PRIVATE locoid_warnings)
include(hdf5.cmake)
include(bvh.cmake)
# The walking-path JSON file (docs/locomotion_data.md).
target_sources(locoid_io PRIVATE path_json.cpp)
target_link_libraries(locoid_io PUBLIC locoid::locomotion nlohmann_json::nlohmann_json)
