# The FCN in libtorch: library tracepick_fcn (alias tracepick::fcn).
# Only the .cc files listed under "torch" include <torch/...> (each such TU costs ~30 s to compile,
# DESIGN.md); the public headers are torch-free, so users of the predictor pay nothing.
find_package(Torch REQUIRED)
find_package(nlohmann_json 3 REQUIRED)

add_library(tracepick_fcn
  fcn_architecture.cc
  fcn_network.cc
  fcn_postprocessing.cc
  fcn_predictor.cc
  fcn_predictor_block.cc
  fcn_model_file.cc
  fcn_precision.cc
  # torch:
  fcn_model.cc
  fcn_trainer.cc
  network_pair_runner.cc
  torchscript_model.cc
  torch_runtime.cc)
add_library(tracepick::fcn ALIAS tracepick_fcn)
find_package(OpenMP REQUIRED)  # the pair runner sets its workers' OpenMP team size (libtorch's runtime)
target_link_libraries(tracepick_fcn PUBLIC tracepick PRIVATE ${TORCH_LIBRARIES} nlohmann_json::nlohmann_json
                      OpenMP::OpenMP_CXX)
# Torch's exported flags (-D_GLIBCXX_USE_CXX11_ABI etc.) only for our own sources.
target_compile_options(tracepick_fcn PRIVATE ${TORCH_CXX_FLAGS})
