target_sources(tracepick PRIVATE
  trajectory_block.cc)
