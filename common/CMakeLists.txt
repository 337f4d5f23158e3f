target_sources(tracepick PRIVATE
  nice_type_name.cc
  random_generator.cc
  triangle_mesh.cc
  value.cc)
