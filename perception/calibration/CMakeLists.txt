# Pen-to-robot (point registration) and hand-eye (ChArUco, cv::calibrateHandEye) calibration, in
# the core library; OpenCV (with contrib aruco) stays out of the headers.
find_package(OpenCV REQUIRED COMPONENTS core imgproc calib3d aruco)
find_package(nlohmann_json 3 REQUIRED)
target_sources(tracepick PRIVATE
  calibration_files.cc
  charuco_board.cc
  hand_eye_calibration.cc
  rigid_registration.cc)
target_link_libraries(tracepick PRIVATE ${OpenCV_LIBS} $<BUILD_INTERFACE:nlohmann_json::nlohmann_json>)
