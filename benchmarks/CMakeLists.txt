find_package(benchmark REQUIRED)

# One Google Benchmark program per layer: <layer>_benchmarks.cc.
foreach(program framework_benchmarks kinematics_benchmarks trajectory_benchmarks ik_benchmarks collision_benchmarks pose_solver_benchmarks)
  if(EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/${program}.cc")
    add_executable(${program} ${program}.cc)
    target_link_libraries(${program} PRIVATE tracepick benchmark::benchmark)
  endif()
endforeach()
