# Joint-space trajectory generation: 1-D profiles, their synchronization over joints, and the
# JointTrajectory value type the planners return.
target_sources(tracepick PRIVATE
  double_s_profile.cc
  joint_trajectory.cc
  kinematic_limits.cc
  path_trajectory.cc
  trajectory_planner.cc
  trapezoidal_profile.cc)
