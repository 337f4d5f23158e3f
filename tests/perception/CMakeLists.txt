# Camera model, depth image and robot <-> image projection.
tracepick_add_test(camera_intrinsics_test camera_intrinsics_test.cc)
tracepick_add_test(depth_image_test depth_image_test.cc)
tracepick_add_test(surface_region_test surface_region_test.cc)
tracepick_add_test(face_clearance_test face_clearance_test.cc)
tracepick_add_test(camera_projection_test camera_projection_test.cc)
tracepick_add_test(image_types_test image_types_test.cc)
# Dataset side of the FCN (issue #5): image files, labels, LabelMe, dataset, augmentation, metrics.
find_package(nlohmann_json 3 REQUIRED)
tracepick_add_test(label_geometry_test label_geometry_test.cc)
tracepick_add_test(image_io_test image_io_test.cc)
tracepick_add_test(preprocessing_test preprocessing_test.cc)
tracepick_add_test(labelme_test labelme_test.cc)
tracepick_add_test(augmentation_test augmentation_test.cc)
tracepick_add_test(fcn_metrics_test fcn_metrics_test.cc)
target_link_libraries(fcn_metrics_test PRIVATE nlohmann_json::nlohmann_json)
tracepick_add_test(dataset_test dataset_test.cc)
# Grasp proposers other than the FCN (issue #8 baselines): pen and analytic.
tracepick_add_test(proposers_test proposers_test.cc)
