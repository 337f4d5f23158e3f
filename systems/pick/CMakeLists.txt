target_sources(tracepick PRIVATE
  grasp_pose_block.cc
  grasp_pose_solver.cc
  ik_block.cc
  trajectory_block.cc)
