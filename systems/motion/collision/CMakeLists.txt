# Collision checking with FCL: tree FK of a RobotModel, robot/environment bodies, allowed-collision
# matrix, configuration, distance and path queries.
find_package(fcl REQUIRED)

target_sources(tracepick PRIVATE
  allowed_collision_matrix.cc
  collision_checker.cc
  collision_pair.cc
  collision_result.cc
  robot_link_poses.cc)

# FCL stays out of the public headers (CollisionChecker is a pimpl), so PRIVATE. As a static
# library tracepick still names fcl as a link dependency in its package: tracepickConfig.cmake
# finds fcl for consumers.
target_link_libraries(tracepick PRIVATE fcl)
