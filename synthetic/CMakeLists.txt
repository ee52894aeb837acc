add_library(locoid_synthetic
  random_system.cpp
  inputs.cpp
  experiments.cpp
  walker_gait.cpp
  walker.cpp
  walker_params.cpp
)
add_library(locoid::synthetic ALIAS locoid_synthetic)
target_include_directories(locoid_synthetic PUBLIC ${PROJECT_SOURCE_DIR})
target_compile_features(locoid_synthetic PUBLIC cxx_std_20)
target_link_libraries(locoid_synthetic PUBLIC locoid::ident Eigen3::Eigen PRIVATE locoid_warnings)
# The procedural walker (docs/locomotion_data.md) builds on the canonical skeleton and the path model.
target_link_libraries(locoid_synthetic PUBLIC locoid::locomotion locoid::skeleton)
