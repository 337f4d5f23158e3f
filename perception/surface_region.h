#pragma once

#include <cstdint>
#include <vector>

#include <Eigen/Core>

#include "tracepick/perception/depth_image.h"

namespace tracepick::perception {

struct SurfaceRegionOptions {
  /// Largest depth difference (m) between 4-neighbours of one surface. Above the camera's noise
  /// between two pixels (~1.1 mm RMS for the D435's 0.8 mm at 0.45 m) and a face's slope up to
  /// ~60 deg (1.2 mm pixels), below the step to the floor beside a 5 mm plate.
  float max_step{0.003f};
  /// The region stays within this many pixels (Chebyshev) of the seed.
  int max_radius_px{80};
  /// Throws std::invalid_argument naming the field and value.
  void Validate() const;
};

/// The surface a pixel lies on, as the depth image shows it: every pixel connected to the seed
/// through 4-neighbours with valid depths that differ by at most max_step. Parts lying on the floor
/// or on each other end at a depth step (or at the invalid pixels the sensor gives there), so it is
/// "the face of this part" without a part-id image. Used by the grasp planner to tell whether a
/// candidate lies on the part the operator touched.
/// An invalid seed (or one outside the image) gives an empty region.
class SurfaceRegion {
 public:
  SurfaceRegion(const DepthImage& depth, int u, int v, const SurfaceRegionOptions& options = {});

  /// Whether (u, v) belongs to the region (false outside the image or the search window).
  bool Contains(int u, int v) const;
  int size() const { return count_; }
  bool empty() const { return count_ == 0; }
  /// The mean pixel (u, v) of the region; the seed for an empty region.
  const Eigen::Vector2d& centroid() const { return centroid_; }

 private:
  int u0_{0}, v0_{0}, width_{0}, height_{0};  // the search window
  std::vector<std::uint8_t> mask_;            // width_ x height_, row-major
  int count_{0};
  Eigen::Vector2d centroid_{Eigen::Vector2d::Zero()};
};

}  // namespace tracepick::perception
