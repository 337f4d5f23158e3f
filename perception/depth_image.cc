#include "tracepick/perception/depth_image.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace tracepick::perception {
namespace {

std::string Text(double value) {
  char buffer[32];
  std::snprintf(buffer, sizeof(buffer), "%.9g", value);
  return buffer;
}

std::string PixelText(int u, int v) { return "(" + std::to_string(u) + ", " + std::to_string(v) + ")"; }

bool IsStorable(float depth) { return depth >= 0.0f && std::isfinite(depth); }

}  // namespace

DepthImage::DepthImage(int width, int height, float fill) {
  if (width < 1 || height < 1) {
    throw std::invalid_argument("DepthImage: the size must be at least 1 x 1, got " + std::to_string(width) + " x " +
                                std::to_string(height));
  }
  if (!IsStorable(fill)) throw std::invalid_argument("DepthImage: the fill depth must be finite and >= 0, got " + Text(fill));
  depths_ = Matrix::Constant(height, width, fill);
}

DepthImage::DepthImage(Matrix depths) : depths_(std::move(depths)) {
  if (depths_.size() == 0) {
    throw std::invalid_argument("DepthImage: the depth matrix is empty (" + std::to_string(depths_.rows()) + " x " +
                                std::to_string(depths_.cols()) + ")");
  }
  for (int v = 0; v < height(); ++v) {
    for (int u = 0; u < width(); ++u) {
      if (!IsStorable(depths_(v, u))) {
        throw std::invalid_argument("DepthImage: the depth at pixel " + PixelText(u, v) +
                                    " must be finite and >= 0 (0 = invalid), got " + Text(depths_(v, u)));
      }
    }
  }
}

float DepthImage::at(int u, int v) const {
  if (!Contains(u, v)) {
    throw std::out_of_range("DepthImage::at: pixel " + PixelText(u, v) + " is outside the " + std::to_string(width()) +
                            " x " + std::to_string(height()) + " image");
  }
  return depths_(v, u);
}

void DepthImage::set(int u, int v, float depth) {
  if (!Contains(u, v)) {
    throw std::out_of_range("DepthImage::set: pixel " + PixelText(u, v) + " is outside the " + std::to_string(width()) +
                            " x " + std::to_string(height()) + " image");
  }
  if (!IsStorable(depth)) {
    throw std::invalid_argument("DepthImage::set: the depth at pixel " + PixelText(u, v) +
                                " must be finite and >= 0 (0 = invalid), got " + Text(depth));
  }
  depths_(v, u) = depth;
}

int DepthImage::CountValid() const {
  int count = 0;
  for (int v = 0; v < height(); ++v) {
    for (int u = 0; u < width(); ++u) count += IsValid(u, v) ? 1 : 0;
  }
  return count;
}

DepthImage DepthImage::Crop(int u0, int v0, int width, int height) const {
  if (width < 1 || height < 1 || u0 < 0 || v0 < 0 || u0 > this->width() - width || v0 > this->height() - height) {
    throw std::invalid_argument("DepthImage::Crop: the window (u0, v0, width, height) = (" + std::to_string(u0) + ", " +
                                std::to_string(v0) + ", " + std::to_string(width) + ", " + std::to_string(height) +
                                ") is not inside the " + std::to_string(this->width()) + " x " +
                                std::to_string(this->height()) + " image");
  }
  return DepthImage(Matrix(depths_.block(v0, u0, height, width)));
}

float DepthImage::MedianDepth(int u, int v, int radius) const {
  if (!Contains(u, v)) {
    throw std::out_of_range("DepthImage::MedianDepth: pixel " + PixelText(u, v) + " is outside the " +
                            std::to_string(width()) + " x " + std::to_string(height()) + " image");
  }
  if (radius < 0) throw std::invalid_argument("DepthImage::MedianDepth: the radius must be >= 0, got " + std::to_string(radius));
  std::vector<float> values;
  const long r2 = static_cast<long>(radius) * radius;
  for (int j = std::max(0, v - radius); j <= std::min(height() - 1, v + radius); ++j) {
    for (int i = std::max(0, u - radius); i <= std::min(width() - 1, u + radius); ++i) {
      const long du = i - u;
      const long dv = j - v;
      if (du * du + dv * dv <= r2 && IsValid(i, j)) values.push_back(depths_(j, i));
    }
  }
  if (values.empty()) return 0.0f;
  const std::size_t mid = values.size() / 2;
  std::nth_element(values.begin(), values.begin() + mid, values.end());
  const float upper = values[mid];
  if (values.size() % 2 == 1) return upper;
  const float lower = *std::max_element(values.begin(), values.begin() + mid);
  return static_cast<float>(0.5 * (static_cast<double>(lower) + upper));
}

}  // namespace tracepick::perception
