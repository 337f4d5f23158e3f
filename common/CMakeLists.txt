target_sources(tracepick PRIVATE
  mesh_io.cc
  nice_type_name.cc
  random_generator.cc
  triangle_mesh.cc
  value.cc)
