target_sources(tracepick PRIVATE
  collision_filter.cc
  depth_clearance.cc
  grasp_pose_block.cc
  grasp_planner.cc
  grasp_pose_solver.cc
  gripper_policy.cc
  ik_block.cc
  mounted_pad_model.cc
  numeric_ik_block.cc
  pick_motion_planner.cc
  pick_outcome.cc
  pick_sequencer.cc
  trajectory_block.cc)
