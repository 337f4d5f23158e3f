# Tests of the example diagrams (examples/): each block at its ports, the closed loop, the
# config loader and the Monte-Carlo evaluation.
function(tracepick_add_example_test name)
  tracepick_add_test(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE tracepick_servo_example)
endfunction()

tracepick_add_example_test(mass_spring_damper_plant_test mass_spring_damper_plant_test.cc)
tracepick_add_example_test(pid_controller_test pid_controller_test.cc)
tracepick_add_example_test(step_response_metrics_test step_response_metrics_test.cc)
tracepick_add_example_test(servo_config_test servo_config_test.cc)
target_compile_definitions(servo_config_test PRIVATE
  TRACEPICK_SERVO_YAML="${PROJECT_SOURCE_DIR}/examples/servo/servo.yaml")
tracepick_add_example_test(servo_diagram_test servo_diagram_test.cc)
