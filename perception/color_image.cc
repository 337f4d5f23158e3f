#include "tracepick/perception/color_image.h"

#include <stdexcept>
#include <string>

namespace tracepick::perception {

ColorImage::ColorImage(int width, int height, Rgb fill) : width_(width), height_(height) {
  if (width < 1 || height < 1) {
    throw std::invalid_argument("ColorImage: size " + std::to_string(width) + " x " +
                                std::to_string(height) + " is empty");
  }
  data_.resize(3 * static_cast<size_t>(width) * height);
  for (size_t i = 0; i < data_.size(); i += 3) {
    data_[i] = fill.r;
    data_[i + 1] = fill.g;
    data_[i + 2] = fill.b;
  }
}

namespace {
void CheckPixel(const ColorImage& image, int u, int v) {
  if (!image.Contains(u, v)) {
    throw std::out_of_range("ColorImage: pixel (" + std::to_string(u) + ", " + std::to_string(v) +
                            ") is outside the " + std::to_string(image.width()) + " x " +
                            std::to_string(image.height()) + " image");
  }
}
}  // namespace

Rgb ColorImage::at(int u, int v) const {
  CheckPixel(*this, u, v);
  return (*this)(u, v);
}

void ColorImage::set(int u, int v, Rgb c) {
  CheckPixel(*this, u, v);
  std::uint8_t* p = &data_[3 * (static_cast<size_t>(v) * width_ + u)];
  p[0] = c.r;
  p[1] = c.g;
  p[2] = c.b;
}

}  // namespace tracepick::perception
