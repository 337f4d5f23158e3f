# Camera model, depth image and robot <-> image projection.
tracepick_add_test(camera_intrinsics_test camera_intrinsics_test.cc)
tracepick_add_test(depth_image_test depth_image_test.cc)
tracepick_add_test(camera_projection_test camera_projection_test.cc)
tracepick_add_test(image_types_test image_types_test.cc)
