# Motion: robot models, kinematics and inverse kinematics, trajectories (algorithms; the blocks
# that wrap them live in systems/pick/).
add_subdirectory(kinematics)
add_subdirectory(trajectory)
add_subdirectory(collision)
add_subdirectory(ik)
add_subdirectory(cartesian)
add_subdirectory(planning)
