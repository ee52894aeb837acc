# locoid_locomotion: the locomotion model (../shared/DESIGN.md 2.6): paths, preprocessing, PS, the cascade,
# synthesis.
locoid_add_library(locomotion
  SOURCES
    path.cpp
    lowpass.cpp
    gait_signals.cpp
    locomotion_model.cpp
    learn.cpp
    sub_model_exchange.cpp
    synthesis.cpp
    warmup_past.cpp
    path_walk.cpp
    gait_oscillator.cpp
    foot_lock.cpp
    leg_kinematics.cpp
    synthesize.cpp
    pelvis_drive.cpp
    turn_response.cpp
    baselines.cpp
  PUBLIC locoid::ident locoid::skeleton locoid::rotation Eigen3::Eigen)
