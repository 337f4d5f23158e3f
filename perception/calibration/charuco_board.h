#pragma once

#include <string>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "tracepick/common/triangle_mesh.h"
#include "tracepick/perception/camera_intrinsics.h"
#include "tracepick/perception/color_image.h"

namespace tracepick::perception {

/// A ChArUco board as OpenCV 4.6's aruco module lays it out (cv::aruco::CharucoBoard::create).
/// Its frame B is OpenCV's board frame: origin at the board's outer corner next to the first
/// square, x along the squares_x columns, y along the squares_y rows, z = 0 on the board.
struct CharucoBoardSpec {
  int squares_x{5};
  int squares_y{7};              ///< odd: OpenCV 4.6 changed the layout of even-row boards
  double square_length{0.04};    ///< m
  double marker_length{0.03};    ///< m
  int dictionary{0};             ///< cv::aruco::PREDEFINED_DICTIONARY_NAME (0 = DICT_4X4_50)

  /// Throws std::invalid_argument naming the field: fewer than 3 squares either way, an even
  /// squares_y, lengths not positive / finite, marker_length >= square_length, or a dictionary
  /// with fewer markers than the board needs.
  void Validate() const;
  /// squares_x - 1 by squares_y - 1 inner chessboard corners.
  int corner_count() const { return (squares_x - 1) * (squares_y - 1); }
};

/// The printed board as flat quads for the renderer: `white` (board and marker bits) and `black`
/// (black squares, marker borders and bits), in frame B, front faces (counter-clockwise seen
/// from the viewer) on the side OpenCV expects the camera; the black quads lie 0.1 mm in front of
/// the white ones so the z-buffer never mixes them. A white margin of `margin` (m) surrounds it.
struct CharucoBoardMeshes {
  TriangleMesh white;
  TriangleMesh black;
  Eigen::Vector3d front_normal_B{0, 0, -1};  ///< unit normal towards the viewer, in B
  Eigen::Vector3d centre_B{0, 0, 0};
};
CharucoBoardMeshes BuildCharucoBoardMeshes(const CharucoBoardSpec& spec, double margin);

/// The inner chessboard corners in B (OpenCV's chessboardCorners order, index = ChArUco id).
std::vector<Eigen::Vector3d> CharucoCornersInBoard(const CharucoBoardSpec& spec);

/// One detection: board pose in the camera, from the ChArUco corners found in an image.
struct CharucoDetection {
  bool ok{false};
  std::string reason;            ///< why not ok
  int markers{0};                ///< ArUco markers decoded
  int corners{0};                ///< ChArUco corners interpolated
  Eigen::Isometry3d X_CB{Eigen::Isometry3d::Identity()};
  double reprojection_rms_px{0.0};
};

/// Detects the board in an RGB image (aruco detectMarkers with subpixel corner refinement,
/// interpolateCornersCharuco, estimatePoseCharucoBoard) with undistorted intrinsics K (same size
/// as the image). Needs at least `min_corners` corners, else ok = false with a reason. Throws
/// std::invalid_argument when the image size differs from K.
CharucoDetection DetectCharucoBoard(const ColorImage& image, const CharucoBoardSpec& spec, const CameraIntrinsics& K,
                                    int min_corners = 6);

}  // namespace tracepick::perception
