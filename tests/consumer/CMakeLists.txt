# Installs tracepick into a scratch prefix and builds/runs an outside project against it
# with find_package(tracepick), to check the installed CMake package and headers.
add_test(NAME consumer.find_package
  COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/run_consumer_test.sh"
          "${CMAKE_BINARY_DIR}" "${CMAKE_CURRENT_BINARY_DIR}/work")
set_tests_properties(consumer.find_package PROPERTIES
  TIMEOUT 300
  LABELS consumer)  # skip with `ctest -LE consumer`
