add_subdirectory(kinematics)
add_subdirectory(trajectory)
add_subdirectory(collision)
add_subdirectory(ik)
