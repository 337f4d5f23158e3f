#pragma once

#include <vector>

#include "tracepick/perception/float_image.h"

namespace tracepick::perception {

/// GG-CNN post-processing (models/common.py, skimage.feature.peak_local_max), on float maps.

/// Gaussian smoothing with standard deviation `sigma_px`, kernel truncated at 4 sigma (scipy's
/// default), border pixels replicated ("nearest"). sigma 0 returns the map unchanged. Throws
/// std::invalid_argument for a negative or non-finite sigma.
FloatImage GaussianSmooth(const FloatImage& map, double sigma_px);

struct MapPeak {
  int u{0};
  int v{0};
  float value{0.0f};
};

/// Local maxima of `map`, best first: pixels equal to the maximum of the (2 d + 1)^2 window
/// around them (d = min_distance_px, clipped at the border) and >= threshold; among equal
/// values the first in row-major order comes first, and a peak closer than d (Chebyshev) to a
/// better one is dropped (plateaus give one peak). At most max_peaks (<= 0: all). The global
/// maximum is always the first peak when it is >= threshold. Throws std::invalid_argument for an
/// empty map, a non-finite value (naming the pixel) or min_distance_px < 1.
std::vector<MapPeak> FindLocalMaxima(const FloatImage& map, int min_distance_px, float threshold, int max_peaks);

}  // namespace tracepick::perception
