#pragma once

#include <Eigen/Core>

namespace tracepick::perception {

/// A depth image: width x height z-depths in metres (float, the distance along the camera's
/// optical axis, as the RealSense Z16 stream gives it after scaling), row-major, pixel (u, v) =
/// (column, row) with the origin top-left. 0 means "no measurement"; so does anything that is not
/// finite and positive (IsValid), so a value written through mutable_data() can never pass as a
/// depth. On disk it will be a 16-bit millimetre PNG (later, with OpenCV).
class DepthImage {
 public:
  using Matrix = Eigen::Matrix<float, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

  /// A width x height image filled with `fill` (default 0: all invalid). Throws
  /// std::invalid_argument for a size < 1 or a fill that is negative or not finite.
  DepthImage(int width, int height, float fill = 0.0f);
  /// Takes `depths` with rows = height, cols = width. Throws std::invalid_argument for an empty
  /// matrix or an entry that is negative or not finite (naming its pixel).
  explicit DepthImage(Matrix depths);

  int width() const { return static_cast<int>(depths_.cols()); }
  int height() const { return static_cast<int>(depths_.rows()); }
  const Matrix& data() const { return depths_; }
  /// Raw access for renderers and drivers; keep entries finite and >= 0.
  Matrix& mutable_data() { return depths_; }

  /// Whether (u, v) is a pixel of the image.
  bool Contains(int u, int v) const { return u >= 0 && v >= 0 && u < width() && v < height(); }
  /// The depth at (u, v) (0 when invalid). Throws std::out_of_range naming (u, v) and the size
  /// outside the image.
  float at(int u, int v) const;
  /// Unchecked.
  float operator()(int u, int v) const { return depths_(v, u); }
  /// Throws std::out_of_range outside the image and std::invalid_argument for a depth that is
  /// negative or not finite (write 0 for "no measurement").
  void set(int u, int v, float depth);

  /// A measured depth: inside the image, finite and > 0. False (not an error) outside the image.
  bool IsValid(int u, int v) const {
    if (!Contains(u, v)) return false;
    const float d = depths_(v, u);
    return d > 0.0f && d <= kMaxFloat;  // also false for NaN and inf
  }
  int CountValid() const;

  /// The sub-image of width x height pixels whose top-left pixel is (u0, v0); pair it with
  /// CameraIntrinsics::Crop of the same window. Throws std::invalid_argument naming the window
  /// unless it lies inside the image.
  DepthImage Crop(int u0, int v0, int width, int height) const;

  /// The median of the valid depths within a disc of `radius` pixels around (u, v) (pixels whose
  /// centre is at most radius from (u, v); radius 0 is the pixel itself), the mean of the two
  /// middle values for an even count. Zeros (holes) are skipped and the median shrugs off
  /// outliers, since single-pixel depth is unreliable (thesis 4.3.1). Returns 0 when the disc holds
  /// no valid depth. Throws std::out_of_range when (u, v) is outside the image and
  /// std::invalid_argument for a negative radius.
  float MedianDepth(int u, int v, int radius) const;

 private:
  static constexpr float kMaxFloat = 3.402823466e+38f;

  Matrix depths_;
};

}  // namespace tracepick::perception
