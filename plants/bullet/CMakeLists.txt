# Bullet plant: library tracepick_bullet (alias tracepick::bullet).
# suction_seal.{h,cc} here is pure geometry (no Bullet) and part of the core library: plants/parts
# adds it to tracepick.

# Double precision Bullet through pkg-config: Debian's BulletConfig*.cmake files are broken
# (DESIGN.md), and bullet-float64.pc also adds -DBT_USE_DOUBLE_PRECISION, which must reach every
# translation unit that includes a Bullet header (it changes the headers' layout). The public
# headers of this library include no Bullet header, so users do not depend on that define.
find_package(PkgConfig REQUIRED)
# GLOBAL: tests that include the internal multibody_builder.h link it too.
pkg_check_modules(BULLET REQUIRED IMPORTED_TARGET GLOBAL bullet-float64)

add_library(tracepick_bullet
  bullet_plant.cc
  cell_render_meshes.cc
  cell_world.cc
  multibody_builder.cc
  one_sided_joint_rows.cc
  scene_generator.cc)
add_library(tracepick::bullet ALIAS tracepick_bullet)
# PRIVATE: the public headers are Bullet-free (only the internal multibody_builder.h includes
# Bullet; code that includes it links PkgConfig::BULLET itself, as the tests do).
target_link_libraries(tracepick_bullet PUBLIC tracepick PRIVATE PkgConfig::BULLET)
