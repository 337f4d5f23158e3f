# Numeric IK: statuses and options, and success statistics over random UR10 poses.
tracepick_add_test(numeric_ik_solver_test numeric_ik_solver_test.cc)
tracepick_add_test(numeric_ik_random_poses_test numeric_ik_random_poses_test.cc)
