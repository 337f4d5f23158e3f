# Tests of the ready-made pick diagrams and their evaluation (diagrams/).
find_package(nlohmann_json 3 REQUIRED)
foreach(t IN ITEMS pick_metrics_test pick_setup_test pick_simulation_config_test pick_simulation_test)
  tracepick_add_test(${t} ${t}.cc)
  target_link_libraries(${t} PRIVATE tracepick_diagrams nlohmann_json::nlohmann_json)
endforeach()
