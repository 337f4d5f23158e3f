# LabelMe / dataset I/O, sample building, metrics, the toy dataset, and image files (core library).
# OpenCV stays out of the public headers, so PRIVATE; the static library still names the OpenCV
# libraries as link dependencies in its package, so tracepickConfig.cmake finds OpenCV for consumers.
find_package(OpenCV REQUIRED COMPONENTS core imgproc imgcodecs photo)  # photo: cv::inpaint
find_package(nlohmann_json 3 REQUIRED)
target_sources(tracepick PRIVATE
  labelme.cc
  dataset.cc
  sample_builder.cc
  fcn_metrics.cc
  toy_dataset.cc)
target_link_libraries(tracepick PRIVATE ${OpenCV_LIBS})
# Header-only and used in .cc files only: BUILD_INTERFACE keeps it out of the exported package.
target_link_libraries(tracepick PRIVATE $<BUILD_INTERFACE:nlohmann_json::nlohmann_json>)
