# The tracepick command-line tool: build/apps/tracepick.
find_package(CLI11 REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(yaml-cpp REQUIRED)

# Everything but main(), as a library so tests/apps can unit-test the pieces (progress bar,
# statistics) and later subcommands can reuse them.
add_library(tracepick_cli_lib STATIC
  tracepick/calibrate_command.cc
  tracepick/command_util.cc
  tracepick/dataset_command.cc
  tracepick/demo_command.cc
  tracepick/diagram_command.cc
  tracepick/evaluate_command.cc
  tracepick/graphviz_render.cc
  tracepick/policy_comparison.cc
  tracepick/progress_bar.cc
  tracepick/run_command.cc
  tracepick/simulate_command.cc
  tracepick/simulate_report.cc
  tracepick/statistics.cc
  tracepick/train_command.cc
  tracepick/version.cc)
target_link_libraries(tracepick_cli_lib
  PUBLIC tracepick tracepick_servo_example CLI11::CLI11 nlohmann_json::nlohmann_json yaml-cpp)
# train / evaluate: the FCN library, and OpenCV for the loss plot and overlay PNGs.
find_package(OpenCV REQUIRED COMPONENTS core imgproc imgcodecs)
target_link_libraries(tracepick_cli_lib PUBLIC tracepick_fcn PRIVATE ${OpenCV_LIBS})
target_link_libraries(tracepick_cli_lib PUBLIC tracepick_diagrams)
# dataset generate: scenes settled in the Bullet plant, labels from geometry.
target_link_libraries(tracepick_cli_lib PUBLIC tracepick_synthetic)
# run --plant hardware: the real cell.
target_link_libraries(tracepick_cli_lib PUBLIC tracepick_hardware)
target_compile_definitions(tracepick_cli_lib PRIVATE
  TRACEPICK_VERSION="${PROJECT_VERSION}"
  TRACEPICK_BUILD_TYPE="$<IF:$<CONFIG:>,unknown,$<CONFIG>>")

# Named tracepick_cli so it does not clash with the library target `tracepick`.
add_executable(tracepick_cli tracepick/main.cc)
target_link_libraries(tracepick_cli PRIVATE tracepick_cli_lib)
set_target_properties(tracepick_cli PROPERTIES OUTPUT_NAME tracepick)

install(TARGETS tracepick_cli RUNTIME DESTINATION "${CMAKE_INSTALL_BINDIR}")
