# locoid_locomotion: the locomotion model (../shared/DESIGN.md 2.6): paths, preprocessing, PS, the cascade,
# synthesis.
add_library(locoid_locomotion
  path.cpp
  lowpass.cpp
  gait_signals.cpp
  locomotion_model.cpp
  learn.cpp
  synthesis.cpp
  path_walk.cpp
  baselines.cpp
)
add_library(locoid::locomotion ALIAS locoid_locomotion)
target_include_directories(locoid_locomotion PUBLIC ${PROJECT_SOURCE_DIR})
target_compile_features(locoid_locomotion PUBLIC cxx_std_20)
target_link_libraries(locoid_locomotion
  PUBLIC locoid::ident locoid::skeleton locoid::rotation Eigen3::Eigen
  PRIVATE locoid_warnings)
