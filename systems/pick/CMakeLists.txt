target_sources(tracepick PRIVATE
  collision_filter.cc
  grasp_pose_block.cc
  grasp_pose_solver.cc
  ik_block.cc
  numeric_ik_block.cc
  trajectory_block.cc)
