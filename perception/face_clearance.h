#pragma once

#include <vector>

#include <Eigen/Core>

#include "tracepick/perception/camera_intrinsics.h"
#include "tracepick/perception/depth_image.h"
#include "tracepick/perception/surface_region.h"

namespace tracepick::perception {

/// How far (m) each pixel of one face lies from that face's boundary, as the depth image shows
/// it: the Euclidean distance transform of the face, less half a pixel (the boundary lies between
/// a face pixel and the first pixel off it), scaled to metres at each pixel's depth. The face is
/// the seed's SurfaceRegion less its pixels farther than plane_tolerance from the region's plane
/// (a least-squares fit, refitted to the points within tolerance): a flood fill also crosses a
/// step the camera smears over several pixels (a shaft on a flange), where no pad seals. A depth
/// step, a hole and the window's edge all bound the face.
///
/// A disc of radius r fits on the face where the clearance is at least r. A search that tries a
/// few positions around a point misses small windows — a 10 mm pad on a 28 mm motor flange beside
/// its 5 mm shaft fits only on ~2 mm of each diagonal — while this finds every one in one pass.
/// Foreshortening (a face seen at an angle) makes the clearance an underestimate across the tilt.
class FaceClearance {
 public:
  /// The face through pixel (u, v), within window_radius_px (Chebyshev) of it; an invalid seed
  /// gives an empty face (no clearance anywhere). plane_tolerance in m (0 = no plane test).
  /// Throws std::invalid_argument for a depth image whose size is not K's, a negative window
  /// radius or tolerance, or bad region options (naming the field).
  FaceClearance(const DepthImage& depth, const CameraIntrinsics& K, int u, int v, int window_radius_px,
                double plane_tolerance, SurfaceRegionOptions options = {});

  /// Whether (u, v) is on the face.
  bool Contains(int u, int v) const;
  bool empty() const { return size_ == 0; }
  int size() const { return size_; }
  /// Clearance (m) at (u, v); 0 off the face.
  double At(int u, int v) const;
  /// The largest clearance (m) on the face.
  double max() const { return max_; }

  /// Face pixels whose clearance is at least `radius` (m) and that lie within max_distance_px of
  /// `near`: the most clearance first, ties nearest `near` first.
  std::vector<Eigen::Vector2i> CentresFor(double radius, const Eigen::Vector2d& near, double max_distance_px) const;

 private:
  int u0_{0}, v0_{0}, width_{0}, height_{0};
  std::vector<float> clearance_;  // m, width_ x height_, row-major; 0 off the face
  int size_{0};
  double max_{0.0};
};

}  // namespace tracepick::perception
