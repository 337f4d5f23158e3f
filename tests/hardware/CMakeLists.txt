# Tests of the hardware plant (ctest prefix hardware.): loopback protocol peers in the test
# process (RTDE server, secondary-interface recorder, libmodbus TCP server) and Aravis's fake
# GigE camera started as a child process.
find_package(PkgConfig REQUIRED)
pkg_check_modules(HW_TEST_LIBMODBUS REQUIRED IMPORTED_TARGET libmodbus)
add_library(tracepick_hardware_testing STATIC rtde_test_server.cc script_recorder.cc ur_test_robot.cc modbus_test_server.cc)
target_link_libraries(tracepick_hardware_testing PUBLIC tracepick_hardware PRIVATE PkgConfig::HW_TEST_LIBMODBUS)
foreach(test rtde_protocol_test rtde_client_test ur_robot_driver_test modbus_gripper_test hardware_plant_test depth_replay_test port_recorder_test tracepen_config_test overdue_step_hold_test port_log_test)
  tracepick_add_test(${test} ${test}.cc)
  target_link_libraries(${test} PRIVATE tracepick_hardware tracepick_hardware_testing)
endforeach()
target_compile_definitions(hardware_plant_test PRIVATE TRACEPICK_HW_SOURCE_DIR="${PROJECT_SOURCE_DIR}/plants/hardware")
# The Modbus test server uses libmodbus directly; the recorder test reads JSON.
target_link_libraries(modbus_gripper_test PRIVATE PkgConfig::HW_TEST_LIBMODBUS)
find_package(nlohmann_json 3 REQUIRED)
target_link_libraries(port_recorder_test PRIVATE nlohmann_json::nlohmann_json)
# The pick diagram of `tracepick run --plant hardware` (apps/tracepick/run_command.h) on the
# loopback peers.
tracepick_add_test(pick_diagram_on_hardware_test pick_diagram_on_hardware_test.cc)
target_link_libraries(pick_diagram_on_hardware_test PRIVATE tracepick_cli_lib tracepick_hardware_testing
  nlohmann_json::nlohmann_json)
# Each camera test process starts the fake camera on 127.0.0.1's GigE Vision port: one at a
# time under ctest -j (same registration as tracepick_add_test, plus a resource lock).
add_executable(aravis_camera_test aravis_camera_test.cc)
target_link_libraries(aravis_camera_test PRIVATE tracepick tracepick_testing GTest::gtest_main tracepick_hardware)
gtest_discover_tests(aravis_camera_test TEST_PREFIX "hardware." DISCOVERY_TIMEOUT 60
                     PROPERTIES RESOURCE_LOCK arv_fake_gv_camera)
# cell.yaml's `cell:` section as the planner's collision model (diagrams/pick_setup.h).
tracepick_add_test(cell_geometry_test cell_geometry_test.cc)
target_link_libraries(cell_geometry_test PRIVATE tracepick_hardware tracepick_diagrams)
