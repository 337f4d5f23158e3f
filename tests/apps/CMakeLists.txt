# Tests of the tracepick command-line tool (apps/): unit tests of its reusable pieces, and
# end-to-end runs of the built executable.
find_package(nlohmann_json 3 REQUIRED)

tracepick_add_test(progress_bar_test progress_bar_test.cc)
target_link_libraries(progress_bar_test PRIVATE tracepick_cli_lib)
tracepick_add_test(statistics_test statistics_test.cc)
target_link_libraries(statistics_test PRIVATE tracepick_cli_lib)
tracepick_add_test(policy_comparison_test policy_comparison_test.cc)
target_link_libraries(policy_comparison_test PRIVATE tracepick_cli_lib nlohmann_json::nlohmann_json)

# Runs build/apps/tracepick as a user would (exit codes, files written, thread independence).
tracepick_add_test(cli_test cli_test.cc)
target_link_libraries(cli_test PRIVATE nlohmann_json::nlohmann_json)
target_compile_definitions(cli_test PRIVATE
  TRACEPICK_CLI="$<TARGET_FILE:tracepick_cli>"
  TRACEPICK_EXPECTED_VERSION="${PROJECT_VERSION}"
  TRACEPICK_SERVO_YAML="${PROJECT_SOURCE_DIR}/examples/servo/servo.yaml")
add_dependencies(cli_test tracepick_cli)

# The simulate report (HTML, annotated depth PNGs), screenshotted in headless Chromium. Not
# through tracepick_add_test, to give its tests an explicit ctest TIMEOUT: Chromium takes several
# seconds to start on a loaded 2-core machine, and a hung browser must not stall CI.
find_program(TRACEPICK_CHROMIUM NAMES chromium chromium-browser
  DOC "Chromium for the report screenshot test (scripts/install_deps.sh installs it)")
find_package(OpenCV REQUIRED COMPONENTS core imgproc imgcodecs)
add_executable(simulate_report_test simulate_report_test.cc)
target_link_libraries(simulate_report_test PRIVATE
  tracepick_cli_lib tracepick tracepick_testing GTest::gtest_main ${OpenCV_LIBS})
target_compile_definitions(simulate_report_test PRIVATE TRACEPICK_CHROMIUM="${TRACEPICK_CHROMIUM}")
gtest_discover_tests(simulate_report_test TEST_PREFIX "apps." DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 120)

# `tracepick run`: one tiny bullet cycle and the option / config errors (hardware peers: tests/hardware).
tracepick_add_test(run_cli_test run_cli_test.cc)
target_link_libraries(run_cli_test PRIVATE nlohmann_json::nlohmann_json tracepick_cli_lib)
target_compile_definitions(run_cli_test PRIVATE TRACEPICK_CLI="$<TARGET_FILE:tracepick_cli>")
add_dependencies(run_cli_test tracepick_cli)
