add_library(locoid_metrics
  model_scores.cpp
  simulation_fit.cpp
  assignment.cpp
  motion_scores.cpp
  footskate.cpp
  capture_evaluation.cpp
)
add_library(locoid::metrics ALIAS locoid_metrics)
target_include_directories(locoid_metrics PUBLIC ${PROJECT_SOURCE_DIR})
target_compile_features(locoid_metrics PUBLIC cxx_std_20)
target_link_libraries(locoid_metrics PUBLIC locoid::ident Eigen3::Eigen PRIVATE locoid_warnings)
# Motion scores need forward kinematics and the heading split of the path model.
target_link_libraries(locoid_metrics PUBLIC locoid::skeleton locoid::rotation locoid::locomotion)
