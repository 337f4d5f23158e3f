# Collision-free joint paths (straight or OMPL RRTConnect).
tracepick_add_test(collision_free_path_test collision_free_path_test.cc)
