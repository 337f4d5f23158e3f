# Synthetic datasets (issue #6): dome camera poses, suction labels from geometry, and the
# generator behind `tracepick dataset generate`. Its own library because scenes are settled in
# the Bullet plant (tracepick_bullet).
add_library(tracepick_synthetic
  dataset_generator.cc
  dome_poses.cc
  grasp_labels.cc
  suction_labels.cc)
add_library(tracepick::synthetic ALIAS tracepick_synthetic)
target_link_libraries(tracepick_synthetic PUBLIC tracepick_bullet)
