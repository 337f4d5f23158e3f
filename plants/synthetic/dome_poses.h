#pragma once

#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace tracepick::synthetic {

/// The thesis's dome trajectory (3.1.1, eq. 3.1-3.3): camera positions on an ellipsoid around a
/// centre, x = a sin(theta) sin(phi) + x0, y = -b sin(theta) cos(phi) + y0, z = c cos(theta) + z0
/// (theta zenith from +z, phi azimuth). The thesis's eq. 3.2 prints "sin(theta) sin(theta)"; that
/// is a typo (it would not be an ellipsoid), cos(phi) is used here.
struct DomeParams {
  double a{0.45}, b{0.45}, c{0.45};            ///< m, semi-axes along x, y, z of the frame W
  Eigen::Vector3d centre{Eigen::Vector3d::Zero()};  ///< m, (x0, y0, z0) in W: what the camera looks at
  double zenith_min{10.0 * M_PI / 180.0};       ///< rad (0 puts a whole azimuth row at one point)
  double zenith_max{50.0 * M_PI / 180.0};       ///< rad, <= pi
  int zenith_steps{3};                          ///< >= 1; 1 = zenith_min only
  double azimuth_min{0.0};                      ///< rad
  double azimuth_max{2.0 * M_PI};               ///< rad; a full turn is not repeated at the end
  int azimuth_steps{8};                         ///< >= 1

  /// Throws std::invalid_argument naming the field and value: a, b, c not finite and > 0, a
  /// centre not finite, zenith outside [0, pi] or min > max, azimuth not finite or min > max,
  /// steps < 1.
  void Validate() const;
};

/// The camera poses X_WC (OpenCV camera: z forward at the centre, x right, y down) in zenith-major
/// order, zenith_steps x azimuth_steps of them. Zenith steps are evenly spaced from min to max
/// inclusive; azimuth steps likewise, except that a full turn (max - min >= 2 pi) leaves out the
/// end that would repeat the start. The image x axis is the azimuth tangent (cos phi, sin phi, 0),
/// defined at the zenith too, so the views turn smoothly around the dome.
std::vector<Eigen::Isometry3d> DomePoses(const DomeParams& params);

}  // namespace tracepick::synthetic
