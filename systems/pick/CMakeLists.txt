target_sources(tracepick PRIVATE
  grasp_pose_solver.cc
  trajectory_block.cc)
