add_subdirectory(framework)
add_subdirectory(analysis)
add_subdirectory(primitives)
add_subdirectory(motion)
