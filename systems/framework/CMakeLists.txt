target_sources(tracepick PRIVATE
  cache_entry.cc
  context.cc
  diagram.cc
  diagram_builder.cc
  diagram_context.cc
  diagram_output_port.cc
  event.cc
  event_dispatcher.cc
  graphviz_writer.cc
  input_port.cc
  leaf_context.cc
  leaf_output_port.cc
  leaf_system.cc
  output_port.cc
  port_base.cc
  state.cc
  system.cc)

# Port-level test helpers (GoogleTest); installed for users' own block tests.
find_package(GTest QUIET)
if(GTest_FOUND)
  add_library(tracepick_testing testing/port_harness.cc)
  add_library(tracepick::testing ALIAS tracepick_testing)
  target_link_libraries(tracepick_testing PUBLIC tracepick GTest::gtest)
  set_target_properties(tracepick_testing PROPERTIES EXPORT_NAME testing)
endif()
