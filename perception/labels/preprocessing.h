#pragma once

#include <string>

#include <Eigen/Core>

#include "tracepick/perception/depth_image.h"
#include "tracepick/perception/float_image.h"

namespace tracepick::perception {

/// A square crop window in full-image pixels: the top-left pixel (u0, v0) and the side `size`.
/// It may reach outside the image (see CropDepth).
struct CropWindow {
  int u0{0};
  int v0{0};
  int size{0};

  /// The window of side `size` centred at pixel (u, v) (rounded to the nearest pixel): u0 =
  /// round(u) - size / 2 (integer division), so for an even size the centre pixel is the one
  /// right/below the geometric centre. Throws std::invalid_argument for size < 1 or non-finite u, v.
  static CropWindow CenteredAt(double u, double v, int size);
  /// Full-image -> crop pixel coordinates and back.
  Eigen::Vector2d ToCrop(const Eigen::Vector2d& uv_full) const;
  Eigen::Vector2d ToFull(const Eigen::Vector2d& uv_crop) const;
};

/// The crop of `window` from `depth`. Pixels of the window outside the image are 0, i.e.
/// invalid (no measurement), so the hole handling below treats them like sensor holes and the
/// network never sees a made-up edge. Throws std::invalid_argument for size < 1.
DepthImage CropDepth(const DepthImage& depth, const CropWindow& window);

/// How depth in metres becomes the network input in [0, 1] (thesis 3.1.4 normalizes to (0, 1)
/// after converting to 0..255; we keep float precision).
enum class DepthNormalization {
  /// value = clamp((z - near) / (far - near), 0, 1): absolute depth; the input depends on the
  /// camera distance, so train and run at the same distance.
  kFixedRange,
  /// value = clamp(0.5 + (z - median) / span, 0, 1) with the median of the crop's valid depths:
  /// relative depth (GG-CNN subtracts the crop mean for the same reason), so the camera height
  /// does not matter; default span 0.2 m (+-10 cm around the median).
  kCropCentered,
};

/// What to do with invalid pixels (0: sensor holes and outside the image).
enum class HoleFilling {
  kInpaint,  ///< cv::inpaint (Telea) on the crop, as GG-CNN does (radius 1 px like GG-CNN)
  kNearest,  ///< fast: each hole takes the mean of its nearest filled 8-neighbours, growing
             ///< inwards from the valid pixels ring by ring (~10x cheaper than kInpaint)
  kZero,     ///< leave them at input value 0 (a "mask" the network can see)
};

struct PreprocessConfig {
  int crop_size{156};
  DepthNormalization normalization{DepthNormalization::kCropCentered};
  double near_m{0.2};   ///< kFixedRange
  double far_m{1.2};    ///< kFixedRange
  double span_m{0.2};   ///< kCropCentered
  HoleFilling holes{HoleFilling::kInpaint};
  double inpaint_radius_px{1.0};  ///< GG-CNN uses 1; 3 costs ~6x more

  /// Throws std::invalid_argument naming the field for crop_size < 1, near >= far, span <= 0,
  /// or a radius < 1.
  void Validate() const;
  /// A one-line description, e.g. the default "crop=156 norm=crop_centered near=0.2 far=1.2
  /// span=0.2 holes=inpaint radius=1" (numbers read back exactly), stored
  /// in model metadata so a model is never used with other preprocessing; Parse reads it back
  /// (std::invalid_argument naming the bad token).
  std::string ToString() const;
  static PreprocessConfig Parse(const std::string& text);
  bool operator==(const PreprocessConfig& o) const;
};

/// Normalizes a depth crop (m) to [0, 1] as `config` says; invalid pixels become 0 (then filled
/// as config.holes says). Throws std::runtime_error when the crop holds no valid depth at all
/// (nothing to normalize or inpaint from).
FloatImage NormalizeDepth(const DepthImage& crop, const PreprocessConfig& config);

/// Fills the pixels where `invalid` is true from their surroundings (cv::inpaint, Telea,
/// radius px); valid pixels are returned unchanged. For images in [0, 1] (values are clamped
/// there; filled values are quantized to 1/65535). `image` and `invalid` must have the same size.
FloatImage InpaintHoles(const FloatImage& image,
                        const Eigen::Matrix<bool, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>&
                            invalid,
                        double radius_px);

/// The kNearest filling: pixels where `invalid` is true get, ring by ring outwards from the valid
/// pixels, the mean of their 8-neighbours filled in earlier rings. Deterministic; needs at least
/// one valid pixel (std::invalid_argument otherwise).
FloatImage FillHolesFromNeighbours(
    const FloatImage& image,
    const Eigen::Matrix<bool, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>& invalid);

/// Crop + normalize + hole handling: the network input for `window`.
FloatImage PreprocessDepth(const DepthImage& depth, const CropWindow& window,
                           const PreprocessConfig& config);

}  // namespace tracepick::perception
