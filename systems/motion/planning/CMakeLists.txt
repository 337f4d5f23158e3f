# Collision-free joint-space paths: the straight segment when free, else OMPL's RRTConnect with the
# FCL collision checker (seeded, iteration-bounded), shortcut, then time-parameterized by PlanPath.
find_package(ompl REQUIRED)
# OMPL_LIBRARIES also lists Boost's development libraries, which Debian's libompl-dev does not
# pull in; libompl.so itself names the Boost runtime libraries it needs.
find_library(TRACEPICK_OMPL_LIBRARY NAMES ompl PATHS ${OMPL_LIBRARY_DIRS} REQUIRED)

target_sources(tracepick PRIVATE collision_free_path.cc)
# OMPL stays out of the public headers, so PRIVATE; SYSTEM silences its headers' pedantic warnings.
target_include_directories(tracepick SYSTEM PRIVATE ${OMPL_INCLUDE_DIRS})
target_link_libraries(tracepick PRIVATE ${TRACEPICK_OMPL_LIBRARY})
