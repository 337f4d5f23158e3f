# Grasp rectangles, label images, preprocessing and augmentation (core library, OpenCV inside).
find_package(OpenCV REQUIRED COMPONENTS core imgproc imgcodecs photo)  # photo: cv::inpaint
target_sources(tracepick PRIVATE
  grasp_rectangle.cc
  label_maps.cc
  preprocessing.cc
  augmentation.cc)
target_link_libraries(tracepick PRIVATE ${OpenCV_LIBS})
