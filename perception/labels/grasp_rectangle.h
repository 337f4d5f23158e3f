#pragma once

#include <array>

#include <Eigen/Core>

namespace tracepick::perception {

/// An oriented grasp rectangle in image pixels (thesis eq. 3.4-3.6, GG-CNN / Cornell): the jaw
/// closes along the line between the two contact points p1 and p2; `width` is that distance and
/// `height` the jaw (finger) size across it.
///
/// theta is the angle of the closing direction p1 -> p2 against the image u axis, measured with
/// v pointing down (so a positive theta turns from +u towards +v on screen), wrapped into
/// [-pi/2, pi/2): a grasp is the same grasp turned by pi, which is why the network learns
/// sin 2 theta and cos 2 theta.
struct GraspRectangle {
  Eigen::Vector2d center{Eigen::Vector2d::Zero()};  ///< (u, v)
  double theta{0.0};                                 ///< rad, in [-pi/2, pi/2)
  double width{0.0};                                 ///< px along the closing direction
  double height{0.0};                                ///< px across it

  /// From the two contact points of a LabelMe `graspI`/`graspO` line and the jaw size in px.
  static GraspRectangle FromContactPoints(const Eigen::Vector2d& p1, const Eigen::Vector2d& p2,
                                          double height);
  /// The four corners, counter-clockwise on screen starting at p1's side.
  std::array<Eigen::Vector2d, 4> Corners() const;
  /// Intersection over union with `other` (exact polygon clipping), in [0, 1].
  double IoU(const GraspRectangle& other) const;
  /// |theta - other.theta| modulo pi, in [0, pi/2].
  double AngleDifference(const GraspRectangle& other) const;
};

/// Wraps an angle into [-pi/2, pi/2) (a grasp angle modulo pi).
double WrapGraspAngle(double theta);

}  // namespace tracepick::perception
