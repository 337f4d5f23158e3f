# TracePen operator input (issue #7): pen sources (simulated operator, replay, live UDP), the
# projection of the pen tip into the image, and the simulated pen-to-robot calibration procedure.
find_package(nlohmann_json 3 REQUIRED)
target_sources(tracepick PRIVATE
  live_pen_source.cc
  operator_model.cc
  pen_calibration_simulation.cc
  pen_datagram.cc
  pen_roi_projector.cc
  pen_types.cc
  replay_pen_source.cc
  simulated_operator.cc
  hand_eye_simulation.cc
  udp_pen_receiver.cc)
target_link_libraries(tracepick PRIVATE $<BUILD_INTERFACE:nlohmann_json::nlohmann_json>)

# The bridge example (pen_datagram.h documents the format it sends).
add_executable(udp_pen_sender_example udp_pen_sender_example.cc)
target_link_libraries(udp_pen_sender_example PRIVATE tracepick)
