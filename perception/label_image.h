#pragma once

#include <cstdint>

#include <Eigen/Core>

namespace tracepick::perception {

/// A per-pixel integer label image (e.g. which part each depth pixel sees), row-major, pixel
/// (u, v) = (column, row), origin top-left. kNone (0) means background / nothing labelled; the
/// simulated camera writes the scene's part id (>= 1) there, robot and cell geometry use
/// negative ids.
class LabelImage {
 public:
  using Matrix = Eigen::Matrix<std::int32_t, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
  static constexpr std::int32_t kNone = 0;

  /// Throws std::invalid_argument for a size < 1.
  LabelImage(int width, int height, std::int32_t fill = kNone);

  int width() const { return static_cast<int>(labels_.cols()); }
  int height() const { return static_cast<int>(labels_.rows()); }
  bool Contains(int u, int v) const { return u >= 0 && v >= 0 && u < width() && v < height(); }
  /// Throws std::out_of_range naming (u, v) outside the image.
  std::int32_t at(int u, int v) const;
  void set(int u, int v, std::int32_t label);
  std::int32_t operator()(int u, int v) const { return labels_(v, u); }
  const Matrix& data() const { return labels_; }
  Matrix& mutable_data() { return labels_; }
  /// Number of pixels carrying `label`.
  int Count(std::int32_t label) const;

 private:
  Matrix labels_;
};

}  // namespace tracepick::perception
