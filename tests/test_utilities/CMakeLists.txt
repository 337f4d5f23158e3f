# Helpers shared by several test executables.
add_library(tracepick_allocation_counter STATIC allocation_counter.cc)
target_link_libraries(tracepick_allocation_counter PUBLIC tracepick)
