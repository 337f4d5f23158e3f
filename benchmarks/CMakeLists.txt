find_package(benchmark REQUIRED)

# One Google Benchmark program per layer: <layer>_benchmarks.cc, linked to the library it measures.
foreach(program framework_benchmarks kinematics_benchmarks trajectory_benchmarks ik_benchmarks collision_benchmarks pose_solver_benchmarks planner_benchmarks rendering_benchmarks)
  if(EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/${program}.cc")
    add_executable(${program} ${program}.cc)
    target_link_libraries(${program} PRIVATE tracepick benchmark::benchmark)
  endif()
endforeach()
if(EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/bullet_benchmarks.cc" AND TARGET tracepick_bullet)
  add_executable(bullet_benchmarks bullet_benchmarks.cc)
  target_link_libraries(bullet_benchmarks PRIVATE tracepick_bullet benchmark::benchmark)
endif()
if(EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/fcn_benchmarks.cc" AND TARGET tracepick_fcn)
  add_executable(fcn_benchmarks fcn_benchmarks.cc)
  target_link_libraries(fcn_benchmarks PRIVATE tracepick_fcn benchmark::benchmark)
endif()
if(EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/hardware_benchmarks.cc" AND TARGET tracepick_hardware)
  # The loopback controller peers of tests/hardware are compiled in (they are test code, not in
  # the library), so the benchmark does not depend on the tests being configured.
  set(_hw_peers ${PROJECT_SOURCE_DIR}/tests/hardware)
  add_executable(hardware_benchmarks hardware_benchmarks.cc ${_hw_peers}/rtde_test_server.cc
                 ${_hw_peers}/script_recorder.cc ${_hw_peers}/ur_test_robot.cc)
  target_include_directories(hardware_benchmarks PRIVATE ${_hw_peers})
  target_link_libraries(hardware_benchmarks PRIVATE tracepick_hardware benchmark::benchmark)
endif()
