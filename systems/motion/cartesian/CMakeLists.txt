# Cartesian (straight-line tool) motions on the UR analytic IK.
target_sources(tracepick PRIVATE cartesian_line.cc)
