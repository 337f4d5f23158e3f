# Tests of the tracepick command-line tool (apps/): unit tests of its reusable pieces, and
# end-to-end runs of the built executable.
find_package(nlohmann_json 3 REQUIRED)

tracepick_add_test(progress_bar_test progress_bar_test.cc)
target_link_libraries(progress_bar_test PRIVATE tracepick_cli_lib)
tracepick_add_test(statistics_test statistics_test.cc)
target_link_libraries(statistics_test PRIVATE tracepick_cli_lib)

# Runs build/apps/tracepick as a user would (exit codes, files written, thread independence).
tracepick_add_test(cli_test cli_test.cc)
target_link_libraries(cli_test PRIVATE nlohmann_json::nlohmann_json)
target_compile_definitions(cli_test PRIVATE
  TRACEPICK_CLI="$<TARGET_FILE:tracepick_cli>"
  TRACEPICK_EXPECTED_VERSION="${PROJECT_VERSION}"
  TRACEPICK_SERVO_YAML="${PROJECT_SOURCE_DIR}/examples/servo/servo.yaml")
add_dependencies(cli_test tracepick_cli)
