# locoid_skeleton: hierarchy, forward kinematics, chain assignment, units, resampling.
add_library(locoid_skeleton skeleton.cpp chains.cpp canonical.cpp motion_ops.cpp)
add_library(locoid::skeleton ALIAS locoid_skeleton)
target_include_directories(locoid_skeleton PUBLIC ${PROJECT_SOURCE_DIR})
target_compile_features(locoid_skeleton PUBLIC cxx_std_20)
target_link_libraries(locoid_skeleton PUBLIC locoid::rotation Eigen3::Eigen PRIVATE locoid_warnings)
