target_sources(tracepick PRIVATE
  adder.cc
  constant_vector_source.cc
  demultiplexer.cc
  gain.cc
  multiplexer.cc
  pass_through.cc
  random_source.cc
  vector_log.cc
  vector_logger.cc
  zero_order_hold.cc)
