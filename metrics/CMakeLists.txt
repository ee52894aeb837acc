# locoid_metrics: model scores (Markov, poles, fit), motion scores (joint angles, positions),
# footskate, gait metrics and the evaluation of a capture; the motion scores need forward
# kinematics and the heading split of the path model.
locoid_add_library(metrics
  SOURCES
    model_scores.cpp
    simulation_fit.cpp
    slope.cpp
    assignment.cpp
    motion_scores.cpp
    footskate.cpp
    gait_metrics.cpp
    capture_evaluation.cpp
    own_walk.cpp
  PUBLIC locoid::ident locoid::skeleton locoid::rotation locoid::locomotion Eigen3::Eigen)
