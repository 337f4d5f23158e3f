# Parts catalogue, part mesh generators (core library). Also adds the engine-free seal test
# plants/bullet/suction_seal.cc (geometry only, used by the Bullet plant's vacuum gripper),
# so it stays in the core library without Bullet.
find_package(yaml-cpp REQUIRED)

target_sources(tracepick PRIVATE
  ${CMAKE_CURRENT_SOURCE_DIR}/../bullet/suction_seal.cc
  mass_properties.cc
  part_builder.cc
  part_catalogue.cc
  part_meshes.cc
  part_type.cc)

# yaml-cpp stays out of the public headers, so PRIVATE (a static tracepick still names it as a link
# dependency: tracepickConfig.cmake must find_dependency(yaml-cpp)).
target_link_libraries(tracepick PRIVATE yaml-cpp)

# yaml-cpp 0.7's node/impl.h trips GCC 12's -Wdangling-pointer (a false positive in its headers).
set_source_files_properties(part_catalogue.cc TARGET_DIRECTORY tracepick
  PROPERTIES COMPILE_OPTIONS "-Wno-dangling-pointer")

# Rewrites models/parts/*.stl|obj from the generators (not installed; a maintainer tool).
add_executable(generate_part_meshes generate_part_meshes.cc)
target_link_libraries(generate_part_meshes PRIVATE tracepick)
