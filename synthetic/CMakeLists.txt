# locoid_synthetic: random systems, inputs and experiments; the procedural walker, built on the
# canonical skeleton and the path model.
locoid_add_library(synthetic
  SOURCES random_system.cpp inputs.cpp experiments.cpp walker_gait.cpp walker.cpp walker_params.cpp
  PUBLIC locoid::ident locoid::locomotion locoid::skeleton Eigen3::Eigen)
