# Fault injection blocks: put between a source and its consumers to test failure handling.
target_sources(tracepick PRIVATE
  camera_fault_injector.cc
  pen_fault_injector.cc)
