# locoid_skeleton: hierarchy, forward kinematics, chain assignment, units, resampling.
locoid_add_library(skeleton
  SOURCES skeleton.cpp chains.cpp canonical.cpp motion_ops.cpp
  PUBLIC locoid::rotation Eigen3::Eigen)
