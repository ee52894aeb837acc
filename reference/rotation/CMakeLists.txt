# locoid_rotation: exp-map, quaternions, the 12 Euler orders and time-series unwrapping (Eigen only).
add_library(locoid_rotation rotation.cpp euler.cpp series.cpp)
add_library(locoid::rotation ALIAS locoid_rotation)
target_include_directories(locoid_rotation PUBLIC ${PROJECT_SOURCE_DIR})
target_compile_features(locoid_rotation PUBLIC cxx_std_20)
target_link_libraries(locoid_rotation PUBLIC Eigen3::Eigen PRIVATE locoid_warnings)
