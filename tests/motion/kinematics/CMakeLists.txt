# Robot model (URDF), kinematic chains, joint limits and the analytic UR IK.
tracepick_add_test(robot_model_test robot_model_test.cc)
tracepick_add_test(urdf_errors_test urdf_errors_test.cc)
tracepick_add_test(kinematic_chain_test kinematic_chain_test.cc)
tracepick_add_test(joint_limits_test joint_limits_test.cc)
tracepick_add_test(ur_kinematics_test ur_kinematics_test.cc)
tracepick_add_test(ur_ik_singularity_test ur_ik_singularity_test.cc)
