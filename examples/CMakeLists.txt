# Example diagrams built on the framework (not installed).
add_subdirectory(servo)
add_subdirectory(pick_motion)
add_subdirectory(bullet_scene)
