# Fault injection blocks (systems/faults) and the camera frame splitter they feed.
tracepick_add_test(fault_injector_test fault_injector_test.cc)
