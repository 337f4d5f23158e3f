find_package(GTest REQUIRED)
include(GoogleTest)

# tracepick_add_test(<name> <sources...>): one gtest executable; its tests are registered with
# ctest as <folder>.<Suite>.<Test> (e.g. primitives.GainTest.ScalarGain), so `ctest -R primitives`
# runs one layer.
function(tracepick_add_test name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE tracepick tracepick_testing GTest::gtest_main)
  get_filename_component(layer "${CMAKE_CURRENT_SOURCE_DIR}" NAME)
  gtest_discover_tests(${name} TEST_PREFIX "${layer}." DISCOVERY_TIMEOUT 60)
endfunction()

add_subdirectory(test_utilities)
add_subdirectory(common)
add_subdirectory(framework)
add_subdirectory(analysis)
add_subdirectory(primitives)
add_subdirectory(motion)
add_subdirectory(examples)
add_subdirectory(apps)
add_subdirectory(pick)
add_subdirectory(perception)
add_subdirectory(plants)
add_subdirectory(parts)
add_subdirectory(rendering)
add_subdirectory(bullet)
add_subdirectory(fcn)
add_subdirectory(consumer)
