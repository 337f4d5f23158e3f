target_sources(tracepick PRIVATE
  camera_intrinsics.cc
  camera_projection.cc
  color_image.cc
  depth_image.cc
  face_clearance.cc
  image_io.cc
  label_image.cc
  surface_region.cc)
# Dataset I/O, labels, preprocessing, metrics (core library, OpenCV for image files).
add_subdirectory(dataset)
add_subdirectory(labels)
# The FCN in libtorch: its own library, tracepick::fcn, so <torch/torch.h> stays out of the core.
add_subdirectory(fcn)
add_subdirectory(calibration)
add_subdirectory(proposers)
