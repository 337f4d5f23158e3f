# Bullet scene example: drops catalogue parts into the bin, renders the eye-in-hand camera above it
# and writes a 16-bit millimetre depth PNG and a colour-coded part-id PNG (OpenCV imwrite: linked
# here only). Not installed.
if(TARGET tracepick_bullet)
  find_package(OpenCV REQUIRED COMPONENTS core imgcodecs)
  add_executable(bullet_scene_example bullet_scene_example.cc)
  target_link_libraries(bullet_scene_example PRIVATE tracepick_bullet ${OpenCV_LIBS})
  target_include_directories(bullet_scene_example PRIVATE ${OpenCV_INCLUDE_DIRS})
  add_test(NAME examples.bullet_scene
           COMMAND bullet_scene_example --parts 2 --seed 3 --out "${CMAKE_CURRENT_BINARY_DIR}/smoke")
endif()
