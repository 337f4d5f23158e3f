#pragma once

#include <cstdint>
#include <random>

#include "tracepick/perception/dataset/fcn_sample.h"

namespace tracepick::perception {

/// Geometric and noise augmentations of an FcnSample (thesis 3.1.4 flips; GG-CNN adds rotations
/// and zoom). Every transform changes input, targets and ground truth together:
/// - targets: 1 channel = suction {quality}; 3 or 4 channels = grasp {quality, sin 2 theta,
///   cos 2 theta[, width / max_width]} (fcn_sample.h). Target images move with nearest-neighbour
///   sampling (labels stay crisp) and the angle channels are re-encoded for the new angle.
/// - suction_discs and grasps move with the image; a grasp's theta is re-wrapped.
/// Coordinates: an S x S crop has its centre at c = ((S - 1) / 2, (S - 1) / 2).
/// Throws std::invalid_argument for a sample whose targets are not S x S like the input, or
/// whose target count is not 1, 3 or 4.

/// Vertical flip (OpenCV flipCode 0, upside down): v -> S - 1 - v, theta -> -theta (wrapped, so
/// -pi/2 stays -pi/2), sin 2 theta -> -sin 2 theta, cos unchanged. Applying it twice gives the
/// sample back exactly.
FcnSample FlipVertical(const FcnSample& sample);
/// Horizontal flip (flipCode 1): u -> S - 1 - u, theta -> -theta as well.
FcnSample FlipHorizontal(const FcnSample& sample);

/// Rotation by `angle` rad about the crop centre, in the same sense as theta (from +u towards
/// +v, i.e. clockwise on screen): a point p goes to c + R(angle) (p - c), a grasp angle to
/// theta + angle (wrapped). Multiples of pi/2 are exact pixel permutations (cv::rotate); other
/// angles resample the input bilinearly, and pixels that come from outside the crop copy the
/// nearest border pixel (input) or are 0 (targets). Ground truth rotated out of the crop is kept
/// (it stays correct geometry; metrics only look at the best pixel).
FcnSample Rotate(const FcnSample& sample, double angle);

/// Zoom by `factor` about the crop centre (GG-CNN: crop a smaller centre window and scale it up):
/// p -> c + factor (p - c); disc radii, rectangle width/height and the width channel scale by
/// factor (width channel clamped to 1). Throws std::invalid_argument for a factor that is not
/// positive and finite.
FcnSample Zoom(const FcnSample& sample, double factor);

/// Adds zero-mean Gaussian noise of `sigma` (input units, i.e. normalized depth; with
/// kCropCentered and span 0.2 m, 0.005 = 1 mm) to every input pixel, clamped to [0, 1].
FcnSample AddDepthNoise(const FcnSample& sample, double sigma, std::mt19937_64& rng);

/// Random augmentation, reproducible from the seed.
struct AugmentationConfig {
  double flip_probability{0.5};      ///< vertical flip (the thesis's augmentation)
  double max_rotation_rad{0.0};      ///< uniform in [-max, max]; 0 = none (GG-CNN: pi)
  bool rotations_multiple_of_90{false};  ///< draw from {0, 90, 180, 270} deg instead (exact)
  double min_zoom{1.0};              ///< uniform in [min, max]
  double max_zoom{1.0};
  double depth_noise_sigma{0.0};

  /// Throws std::invalid_argument naming the field.
  void Validate() const;
};

class Augmenter {
 public:
  /// Validates `config`.
  Augmenter(const AugmentationConfig& config, std::uint64_t seed);
  /// One random variant: flip (with its probability), then rotation, then zoom (applied as one
  /// combined resampling), then noise.
  FcnSample operator()(const FcnSample& sample);
  /// The samples followed by `copies` augmented variants of each (the thesis doubled its data
  /// with flips: copies = 1 with flip_probability = 1).
  std::vector<FcnSample> Expand(const std::vector<FcnSample>& samples, int copies);

 private:
  AugmentationConfig config_;
  std::mt19937_64 rng_;
};

}  // namespace tracepick::perception
