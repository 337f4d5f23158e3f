target_sources(tracepick PRIVATE
  monte_carlo.cc
  simulator.cc)
