# The servo example: a discrete mass-spring-damper plant under PID control. Not installed: it is
# a template to copy and the model behind `tracepick demo`.
find_package(yaml-cpp REQUIRED)

add_library(tracepick_servo_example STATIC
  mass_spring_damper_plant.cc
  pid_controller.cc
  servo_config.cc
  servo_diagram.cc
  servo_trial.cc
  step_response_metrics.cc)
target_link_libraries(tracepick_servo_example PUBLIC tracepick PRIVATE yaml-cpp)

add_executable(servo_example servo_example.cc)
target_link_libraries(servo_example PRIVATE tracepick_servo_example)

# yaml-cpp 0.7's node/impl.h trips GCC 12's -Wdangling-pointer (a false positive in its headers).
set_source_files_properties(servo_config.cc PROPERTIES COMPILE_OPTIONS "-Wno-dangling-pointer")
