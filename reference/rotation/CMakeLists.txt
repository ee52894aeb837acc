# locoid_rotation: exp-map, quaternions, the 12 Euler orders and time-series unwrapping (Eigen only).
locoid_add_library(rotation SOURCES rotation.cpp euler.cpp series.cpp PUBLIC Eigen3::Eigen)
