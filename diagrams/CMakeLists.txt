# Ready-made pick diagrams and their Monte-Carlo evaluation: library tracepick_diagrams (alias
# tracepick::diagrams). It ties the layers together (Bullet plant, FCN, motion, TracePen), so it
# is its own library; the core knows nothing of it.
find_package(nlohmann_json 3 REQUIRED)
find_package(yaml-cpp REQUIRED)

add_library(tracepick_diagrams
  pick_diagram.cc
  pick_metrics.cc
  pick_setup.cc
  pick_simulation.cc
  pick_simulation_config.cc
  pick_trial_record.cc)
add_library(tracepick::diagrams ALIAS tracepick_diagrams)
target_link_libraries(tracepick_diagrams
  PUBLIC tracepick tracepick_bullet tracepick_fcn
  PRIVATE nlohmann_json::nlohmann_json yaml-cpp)
