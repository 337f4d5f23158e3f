# The pick-motion example: IK, joint-space and Cartesian-line segments of one bin pick on the
# UR10, each checked for collisions against a table and a bin. Not installed.
add_executable(pick_motion_example pick_motion_example.cc)
target_link_libraries(pick_motion_example PRIVATE tracepick)
add_test(NAME examples.pick_motion COMMAND pick_motion_example)
