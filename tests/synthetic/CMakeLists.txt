# Tests of the synthetic dataset generator (ctest prefix synthetic.). The physics test drives the
# Bullet cell with the arm helpers of tests/bullet.
foreach(test dome_poses_test suction_labels_test dataset_generator_test suction_physics_test grasp_labels_test
             grasp_physics_test)
  tracepick_add_test(${test} ${test}.cc)
  target_link_libraries(${test} PRIVATE tracepick_synthetic)
endforeach()
# Runs the built tracepick executable (`dataset generate`) as a user would.
tracepick_add_test(dataset_cli_test dataset_cli_test.cc)
target_compile_definitions(dataset_cli_test PRIVATE TRACEPICK_CLI="$<TARGET_FILE:tracepick_cli>")
add_dependencies(dataset_cli_test tracepick_cli)
