#pragma once

#include <Eigen/Core>

namespace tracepick::perception {

/// Brown-Conrady lens distortion (OpenCV / librealsense order k1, k2, p1, p2, k3), applied to
/// normalized image coordinates (x/z, y/z). Only a placeholder for now: the depth stream of a
/// RealSense D4xx is rectified (its coefficients are all zero), so CameraIntrinsics::Project and
/// BackProject refuse intrinsics that carry non-zero coefficients instead of ignoring them.
struct BrownConradyCoefficients {
  double k1 = 0.0;
  double k2 = 0.0;
  double p1 = 0.0;
  double p2 = 0.0;
  double k3 = 0.0;

  bool IsZero() const { return k1 == 0.0 && k2 == 0.0 && p1 == 0.0 && p2 == 0.0 && k3 == 0.0; }
};

/// A point projected into the image. `uv` is meaningful only when `in_front`; it is (0, 0) (never
/// NaN or inf) for a point at or behind the camera plane.
struct PixelProjection {
  Eigen::Vector2d uv = Eigen::Vector2d::Zero();
  bool in_front = false;  ///< z > 0 in the camera frame
  bool in_image = false;  ///< in front, and uv lies on a pixel of the image (CameraIntrinsics::Contains)

  bool ok() const { return in_front && in_image; }
};

/// Pinhole intrinsics of a camera C in the OpenCV convention: z forward, x right, y down; pixel
/// (u, v) with u along x (columns) and v along y (rows), origin top-left. The integer pixel (i, j)
/// has its centre at (u, v) = (i, j), as in OpenCV and librealsense (ppx/ppy), so the image covers
/// u in [-0.5, width - 0.5) and v in [-0.5, height - 0.5).
///
///   u = fx x / z + cx,   v = fy y / z + cy   (thesis eq. 3.26, K = [fx 0 cx; 0 fy cy; 0 0 1])
///
/// Depth is z-depth (distance along the optical axis, the RealSense Z16 convention), not the range
/// along the ray. Immutable; copies are cheap.
class CameraIntrinsics {
 public:
  /// Throws std::invalid_argument naming the value for width or height < 1, fx or fy not positive
  /// and finite, cx or cy not finite, or non-finite distortion coefficients. The principal point
  /// may lie outside the image (a crop can move it there).
  CameraIntrinsics(int width, int height, double fx, double fy, double cx, double cy,
                   const BrownConradyCoefficients& distortion = {});

  /// Square pixels, principal point at the image centre ((width - 1) / 2, (height - 1) / 2) and
  /// fx = fy = (width / 2) / tan(hfov / 2). Throws std::invalid_argument for hfov outside (0, pi).
  static CameraIntrinsics FromHorizontalFov(int width, int height, double hfov);

  /// Nominal intrinsics of a RealSense D435/D435i depth stream (the thesis's camera), for
  /// simulation and tests only: a real unit must use its own calibration (rs2_intrinsics), which
  /// differs by a few percent. Both come from the datasheet's nominal depth field of view,
  /// 87 deg x 58 deg (+-3 deg), of the 1280 x 800 OV9282 depth imagers:
  /// - the imager: FromHorizontalFov(1280, 800, 87 deg): fx = fy = 640 / tan(43.5 deg) = 674.4 px,
  ///   vertical FOV 2 atan(400 / 674.4) = 61.3 deg;
  /// - 1280 x 720: the imager with 40 rows cut at top and bottom: fx = fy = 674.4, (cx, cy) =
  ///   (639.5, 359.5), 87 deg x 56.2 deg (close to the datasheet's 87 x 58);
  /// - 640 x 480: the imager scaled by 0.6 (768 x 480) and its 64 outer columns cut each side,
  ///   which keeps pixels square and the full 800-row height: fx = fy = 404.6, (cx, cy) =
  ///   (319.5, 239.5), 76.7 deg x 61.3 deg. This derivation is ours (not verified on hardware);
  ///   published D435 640 x 480 calibrations (fx ~ 380-390 px) also show a narrower HFOV there.
  /// Intel's depth white paper uses HFOV 90 deg for the D435 (reference/motion-hardware.md).
  static CameraIntrinsics RealSenseD435iDepth1280x720();
  static CameraIntrinsics RealSenseD435iDepth640x480();

  int width() const { return width_; }
  int height() const { return height_; }
  double fx() const { return fx_; }
  double fy() const { return fy_; }
  double cx() const { return cx_; }
  double cy() const { return cy_; }
  const BrownConradyCoefficients& distortion() const { return distortion_; }
  bool has_distortion() const { return !distortion_.IsZero(); }

  /// K of eq. 3.26.
  Eigen::Matrix3d K() const;
  /// Horizontal and vertical field of view through the image edges (rad); with the principal
  /// point off centre, the sum of the angles on both sides.
  double horizontal_fov() const;
  double vertical_fov() const;

  /// Whether (u, v) lies on a pixel: u in [-0.5, width - 0.5), v in [-0.5, height - 0.5).
  bool Contains(double u, double v) const;

  /// Projects p_C (camera frame, m). Throws std::invalid_argument for a non-finite point and
  /// std::logic_error when the intrinsics have distortion (not implemented yet).
  PixelProjection Project(const Eigen::Vector3d& p_C) const;

  /// The point p_C at z-depth `depth` (m) whose projection is (u, v); (u, v) may lie outside the
  /// image. Throws std::invalid_argument for non-finite u, v or a depth that is not positive and
  /// finite, std::logic_error with distortion.
  Eigen::Vector3d BackProject(double u, double v, double depth) const;

  /// The ray through (u, v) scaled to z = 1: ((u - cx) / fx, (v - cy) / fy, 1). No checks (hot loops).
  Eigen::Vector3d RayAtUnitDepth(double u, double v) const {
    return Eigen::Vector3d((u - cx_) / fx_, (v - cy_) / fy_, 1.0);
  }

  /// The intrinsics of the sub-image of `width` x `height` pixels whose top-left pixel is (u0, v0)
  /// of this image: the principal point moves by (-u0, -v0). The window must lie inside the image
  /// (std::invalid_argument naming the window otherwise), as DepthImage::Crop requires.
  CameraIntrinsics Crop(int u0, int v0, int width, int height) const;

  /// The intrinsics of this image resized to new_width x new_height the way cv::resize maps pixel
  /// centres (u' + 0.5 = s (u + 0.5) with s = new_width / width, likewise for v): fx' = s fx and
  /// cx' = s (cx + 0.5) - 0.5. Distortion coefficients act on normalized coordinates and are kept.
  /// Throws std::invalid_argument for a size < 1.
  CameraIntrinsics Resize(int new_width, int new_height) const;

  /// Resize to (round(width * factor), round(height * factor)); the scale applied per axis is the
  /// ratio of the rounded sizes, which is what cv::resize does for that dsize. Throws
  /// std::invalid_argument for a factor that is not positive and finite or gives a size < 1.
  CameraIntrinsics Scale(double factor) const;

 private:
  void CheckNoDistortion(const char* method) const;

  int width_;
  int height_;
  double fx_;
  double fy_;
  double cx_;
  double cy_;
  BrownConradyCoefficients distortion_;
};

}  // namespace tracepick::perception
