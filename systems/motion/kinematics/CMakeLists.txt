# Robot models (URDF via urdfdom), kinematic chains, joint limits and the analytic UR IK.
find_package(urdfdom REQUIRED)

target_sources(tracepick PRIVATE
  dh_parameters.cc
  joint_limits.cc
  kinematic_chain.cc
  models_directory.cc
  robot_model.cc
  robot_model_urdf.cc
  ur_ik_result.cc
  ur_kinematics.cc)

# urdfdom stays out of the public headers, so PRIVATE. As a static library (the default) tracepick
# still names urdfdom::urdfdom_model as a link dependency in its package: tracepickConfig.cmake
# finds urdfdom for consumers.
target_link_libraries(tracepick PRIVATE urdfdom::urdfdom_model)

# ModelsDirectory(): the source tree's models/ for the build tree, the installed copy after
# `cmake --install` (TRACEPICK_MODELS_DIR overrides both at run time).
set_source_files_properties("${CMAKE_CURRENT_SOURCE_DIR}/models_directory.cc"
  TARGET_DIRECTORY tracepick
  PROPERTIES COMPILE_DEFINITIONS
    "TRACEPICK_SOURCE_MODELS_DIR=\"${PROJECT_SOURCE_DIR}/models\";TRACEPICK_INSTALL_MODELS_DIR=\"${CMAKE_INSTALL_FULL_DATADIR}/tracepick/models\"")
install(DIRECTORY "${PROJECT_SOURCE_DIR}/models/"
  DESTINATION "${CMAKE_INSTALL_DATADIR}/tracepick/models")
