add_subdirectory(kinematics)
add_subdirectory(trajectory)
add_subdirectory(ik)
