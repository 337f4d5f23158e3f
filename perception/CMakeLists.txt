target_sources(tracepick PRIVATE
  camera_intrinsics.cc
  camera_projection.cc
  depth_image.cc)
