#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

namespace tracepick::perception {

/// One 8-bit RGB pixel.
struct Rgb {
  std::uint8_t r{0}, g{0}, b{0};
  bool operator==(const Rgb& o) const { return r == o.r && g == o.g && b == o.b; }
};

/// An 8-bit RGB image, row-major and interleaved (r, g, b per pixel), pixel (u, v) = (column,
/// row) with the origin top-left, as OpenCV's CV_8UC3 but in RGB order (swap to BGR at the
/// OpenCV boundary).
class ColorImage {
 public:
  /// Throws std::invalid_argument for a size < 1.
  ColorImage(int width, int height, Rgb fill = {});

  int width() const { return width_; }
  int height() const { return height_; }
  bool Contains(int u, int v) const { return u >= 0 && v >= 0 && u < width_ && v < height_; }
  /// Throws std::out_of_range naming (u, v) and the size outside the image.
  Rgb at(int u, int v) const;
  void set(int u, int v, Rgb c);
  /// Unchecked.
  Rgb operator()(int u, int v) const {
    const std::uint8_t* p = &data_[3 * (static_cast<size_t>(v) * width_ + u)];
    return {p[0], p[1], p[2]};
  }
  const std::vector<std::uint8_t>& data() const { return data_; }
  std::vector<std::uint8_t>& mutable_data() { return data_; }

 private:
  int width_;
  int height_;
  std::vector<std::uint8_t> data_;
};

}  // namespace tracepick::perception
