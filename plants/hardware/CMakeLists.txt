# Real-hardware plant: library tracepick_hardware (alias tracepick::hardware). Speaks the public
# protocols itself (UR RTDE + secondary interface over TCP, Modbus TCP through libmodbus, GenICam
# through Aravis); the public headers include neither libmodbus nor Aravis, so users need neither.
find_package(PkgConfig REQUIRED)
pkg_check_modules(MODBUS REQUIRED IMPORTED_TARGET libmodbus)
# aravis-0.8.pc lists libusb-1.0 / libxml-2.0 / zlib as Requires.private, so their -dev packages
# are in scripts/install_deps.sh. The names PkgConfig::MODBUS / PkgConfig::ARAVIS match what
# tracepickConfig.cmake defines for the installed `hardware` component.
pkg_check_modules(ARAVIS REQUIRED IMPORTED_TARGET aravis-0.8)
find_package(yaml-cpp REQUIRED)
find_package(nlohmann_json 3 REQUIRED)

add_library(tracepick_hardware
  rtde_protocol.cc
  tcp_socket.cc
  rtde_client.cc
  ur_script.cc
  secondary_interface.cc
  robot_limits.cc
  ur_robot_driver.cc
  gripper_register_map.cc
  modbus_gripper.cc
  depth_replay.cc
  aravis_camera.cc
  cell_config_yaml.cc
  hardware_plant.cc
  port_recorder.cc
  tracepen_config.cc
  overdue_step_hold.cc
  port_log.cc
  recorded_cell.cc)
add_library(tracepick::hardware ALIAS tracepick_hardware)
target_link_libraries(tracepick_hardware PUBLIC tracepick PRIVATE PkgConfig::MODBUS PkgConfig::ARAVIS yaml-cpp
  $<BUILD_INTERFACE:nlohmann_json::nlohmann_json>)
