# Tests of the bullet layer (ctest prefix bullet.). Some reach into Bullet through the internal
# multibody_builder.h, so they link Bullet (double precision) themselves.
foreach(test multibody_builder_test one_sided_joint_rows_test cell_world_test gripper_test jaw_lock_test thesis_parts_test scene_generator_test bullet_plant_test)
  tracepick_add_test(${test} ${test}.cc)
  target_link_libraries(${test} PRIVATE tracepick_bullet PkgConfig::BULLET)
endforeach()
