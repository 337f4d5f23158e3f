# The plant port contract (shared by the Bullet and hardware plants) is part of the core library,
# as are the pieces of the simulated cell that need no physics engine: the parts catalogue and
# meshes (parts/) and the depth/label/color renderer (rendering/).
target_sources(tracepick PRIVATE camera_frame_splitter.cc plant_ports.cc)
add_subdirectory(parts)
add_subdirectory(rendering)
# The Bullet plant is its own library, tracepick::bullet (links Bullet double precision).
add_subdirectory(bullet)
add_subdirectory(synthetic)
add_subdirectory(hardware)
