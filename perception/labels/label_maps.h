#pragma once

#include <vector>

#include <Eigen/Core>

#include "tracepick/perception/dataset/labelme.h"
#include "tracepick/perception/float_image.h"
#include "tracepick/perception/labels/grasp_rectangle.h"

namespace tracepick::perception {

/// Diameters of the suction label discs per group, in pixels. Defaults are the thesis's (3.1.4):
/// suctionL 15 px, suctionM 20 px, suctionS 15 px (4.5, 6 and 4.5 mm there, i.e. 0.3 mm/px).
struct SuctionDiscDiameters {
  double suction_l_px{15.0};
  double suction_m_px{20.0};
  double suction_s_px{15.0};

  /// The diameter for a suction group; throws std::invalid_argument for a grasp label.
  double For(LabelKind kind) const;
  /// Diameters from physical pad contact diameters (m) seen at z-depth `depth_m` by a camera
  /// with focal length `fx_px`: d_px = d_m * fx / z. Throws std::invalid_argument for values
  /// that are not positive and finite.
  static SuctionDiscDiameters FromPadDiameters(double large_m, double medium_m, double small_m,
                                               double depth_m, double fx_px);
};

/// How grasp label rectangles become images.
struct GraspLabelConfig {
  /// The rectangle side across the closing direction (2 d of eq. 3.5), px; the thesis does not
  /// state d, 20 px is about a jaw finger at its working distance.
  double jaw_height_px{20.0};
  /// The width image stores width / max_width_px, clamped to [0, 1] (GG-CNN's scaling).
  double max_width_px{150.0};
  /// Quality = 1 on the whole rectangle (thesis fig. 3.7) or, as GG-CNN, only on its middle
  /// third along the closing direction (where the jaw centre must be).
  bool center_third_only{false};
};

/// A disc in pixels: (u, v, radius).
using LabelDisc = Eigen::Vector3d;

/// The suction disc for a labelled point: radius = diameter / 2 for its group.
LabelDisc SuctionDisc(const Eigen::Vector2d& uv, LabelKind kind,
                      const SuctionDiscDiameters& diameters);

/// The suction position label image (thesis fig. 3.5 c): 1 on every pixel whose centre lies
/// within one of the discs (distance <= radius), 0 elsewhere; parts of discs outside the image
/// are cut off. Throws std::invalid_argument for a size < 1 or a negative / non-finite disc.
FloatImage RenderSuctionLabel(int width, int height, const std::vector<LabelDisc>& discs);

/// The grasp label images (thesis 3.1.4, GG-CNN): quality (1 inside a rectangle, 0 outside),
/// sin 2 theta, cos 2 theta and width / max_width on the quality pixels, 0 elsewhere. Where
/// rectangles overlap, the later one wins (like drawing them in order).
struct GraspLabelMaps {
  FloatImage quality, sin2, cos2, width;
};
GraspLabelMaps RenderGraspLabels(int width, int height, const std::vector<GraspRectangle>& grasps,
                                 const GraspLabelConfig& config);

/// Whether the pixel centre (u, v) lies inside the rectangle (boundary included).
bool RectangleContains(const GraspRectangle& rect, const Eigen::Vector2d& uv);

/// sin 2 theta, cos 2 theta -> theta in [-pi/2, pi/2) (0.5 atan2). Returns 0 for (0, 0).
double DecodeGraspAngle(double sin2, double cos2);

}  // namespace tracepick::perception
