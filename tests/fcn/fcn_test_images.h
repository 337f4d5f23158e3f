#pragma once

#include <algorithm>
#include <vector>

#include "tracepick/perception/float_image.h"

namespace tracepick::perception::testing {

/// A size x size input with a repeating ramp (values in [0, 1]): every pixel differs from its
/// neighbours, so a wrong layout or precision shows in the outputs.
inline FloatImage Ramp(int size) {
  FloatImage image(size, size);
  for (int v = 0; v < size; ++v)
    for (int u = 0; u < size; ++u) image(v, u) = static_cast<float>((u + 2 * v) % 17) / 16.0f;
  return image;
}

/// The largest absolute difference between two networks' outputs, channel by channel (the first
/// a.size() channels; callers check the counts).
inline float MaxAbsDifference(const std::vector<FloatImage>& a, const std::vector<FloatImage>& b) {
  float worst = 0.0f;
  for (std::size_t c = 0; c < a.size() && c < b.size(); ++c) {
    worst = std::max(worst, (a[c] - b[c]).cwiseAbs().maxCoeff());
  }
  return worst;
}

}  // namespace tracepick::perception::testing
