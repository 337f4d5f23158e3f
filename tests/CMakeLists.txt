find_package(GTest REQUIRED)
include(GoogleTest)

# tracepick_add_test(<name> <sources...>): one gtest executable, its tests registered with ctest.
function(tracepick_add_test name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE tracepick tracepick_testing GTest::gtest_main)
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60)
endfunction()

add_subdirectory(framework)
add_subdirectory(analysis)
add_subdirectory(primitives)
add_subdirectory(consumer)
