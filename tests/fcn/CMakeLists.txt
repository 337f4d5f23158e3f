# Tests of the fcn layer (ctest prefix fcn.): the libtorch FCN and the train / evaluate commands.
tracepick_add_test(fcn_model_test fcn_model_test.cc)
target_link_libraries(fcn_model_test PRIVATE tracepick_fcn)
target_compile_definitions(fcn_model_test PRIVATE TRACEPICK_FCN_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data")

tracepick_add_test(fcn_trainer_test fcn_trainer_test.cc)
target_link_libraries(fcn_trainer_test PRIVATE tracepick_fcn)

tracepick_add_test(fcn_predictor_test fcn_predictor_test.cc fcn_predictor_block_test.cc)
target_link_libraries(fcn_predictor_test PRIVATE tracepick_fcn)

# In process and through the executable.
find_package(nlohmann_json 3 REQUIRED)
tracepick_add_test(fcn_commands_test fcn_commands_test.cc)
target_link_libraries(fcn_commands_test PRIVATE tracepick_cli_lib nlohmann_json::nlohmann_json)
target_compile_definitions(fcn_commands_test PRIVATE TRACEPICK_CLI="$<TARGET_FILE:tracepick_cli>")
add_dependencies(fcn_commands_test tracepick_cli)

# The shipped models under models/fcn/ (found through motion::FindModelFile), on rendered pick views.
tracepick_add_test(shipped_model_test shipped_model_test.cc)
target_link_libraries(shipped_model_test PRIVATE tracepick_fcn tracepick_synthetic)

tracepick_add_test(fcn_inference_speedups_test fcn_inference_speedups_test.cc)
target_link_libraries(fcn_inference_speedups_test PRIVATE tracepick_fcn)
