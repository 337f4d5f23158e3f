#include "tracepick/perception/label_image.h"

#include <stdexcept>
#include <string>

namespace tracepick::perception {

LabelImage::LabelImage(int width, int height, std::int32_t fill) {
  if (width < 1 || height < 1) {
    throw std::invalid_argument("LabelImage: size " + std::to_string(width) + " x " +
                                std::to_string(height) + " is empty");
  }
  labels_ = Matrix::Constant(height, width, fill);
}

namespace {
void CheckPixel(const LabelImage& image, int u, int v) {
  if (!image.Contains(u, v)) {
    throw std::out_of_range("LabelImage: pixel (" + std::to_string(u) + ", " + std::to_string(v) +
                            ") is outside the " + std::to_string(image.width()) + " x " +
                            std::to_string(image.height()) + " image");
  }
}
}  // namespace

std::int32_t LabelImage::at(int u, int v) const {
  CheckPixel(*this, u, v);
  return labels_(v, u);
}

void LabelImage::set(int u, int v, std::int32_t label) {
  CheckPixel(*this, u, v);
  labels_(v, u) = label;
}

int LabelImage::Count(std::int32_t label) const { return static_cast<int>((labels_.array() == label).count()); }

}  // namespace tracepick::perception
