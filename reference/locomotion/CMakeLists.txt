# locoid_locomotion: the locomotion model (../shared/DESIGN.md 2.6) as a pipeline of stages
# (docs/locomotion.md, "Pipeline"): capture, signals, trajectory, cascade, cleanup, walk check;
# learn and synthesize orchestrate them.
locoid_add_library(locomotion
  SOURCES
    tuning.cpp
    capture.cpp
    walking_part.cpp
    lowpass.cpp
    gait_signals.cpp
    locomotion_model.cpp
    model_signals.cpp
    cascade.cpp
    initial_states.cpp
    turn_response.cpp
    sub_model_exchange.cpp
    principal_outputs.cpp
    sub_model_identification.cpp
    learn.cpp
    path.cpp
    path_walk.cpp
    trajectory.cpp
    gait_oscillator.cpp
    zigzag.cpp
    pelvis_drive.cpp
    warmup_past.cpp
    contacts.cpp
    training_feet.cpp
    leg_kinematics.cpp
    foot_lock.cpp
    walk_check.cpp
    speed_law.cpp
    synthesize.cpp
    baselines.cpp
  PUBLIC locoid::ident locoid::skeleton locoid::rotation Eigen3::Eigen)
