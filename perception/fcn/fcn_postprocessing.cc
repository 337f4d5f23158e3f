#include "tracepick/perception/fcn/fcn_postprocessing.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace tracepick::perception {
namespace {

// Max over a (2 r + 1) window along rows, then columns (separable), border clipped.
FloatImage MaxFilter(const FloatImage& map, int r) {
  const Eigen::Index rows = map.rows(), cols = map.cols();
  FloatImage horizontal(rows, cols), out(rows, cols);
  for (Eigen::Index v = 0; v < rows; ++v) {
    for (Eigen::Index u = 0; u < cols; ++u) {
      const Eigen::Index lo = std::max<Eigen::Index>(0, u - r), hi = std::min<Eigen::Index>(cols - 1, u + r);
      horizontal(v, u) = map.row(v).segment(lo, hi - lo + 1).maxCoeff();
    }
  }
  for (Eigen::Index v = 0; v < rows; ++v) {
    const Eigen::Index lo = std::max<Eigen::Index>(0, v - r), hi = std::min<Eigen::Index>(rows - 1, v + r);
    out.row(v) = horizontal.middleRows(lo, hi - lo + 1).colwise().maxCoeff();
  }
  return out;
}

}  // namespace

FloatImage GaussianSmooth(const FloatImage& map, double sigma_px) {
  if (!std::isfinite(sigma_px) || sigma_px < 0.0) {
    throw std::invalid_argument("GaussianSmooth: sigma " + std::to_string(sigma_px) + " px is not finite and >= 0");
  }
  if (sigma_px == 0.0 || map.size() == 0) return map;
  const int radius = static_cast<int>(std::ceil(4.0 * sigma_px));
  std::vector<float> kernel(static_cast<std::size_t>(2 * radius + 1));
  double sum = 0.0;
  for (int i = -radius; i <= radius; ++i) {
    const double w = std::exp(-0.5 * i * i / (sigma_px * sigma_px));
    kernel[static_cast<std::size_t>(i + radius)] = static_cast<float>(w);
    sum += w;
  }
  for (float& w : kernel) w = static_cast<float>(w / sum);
  // Separable; each pass adds whole rows (Eigen vectorizes them), the horizontal pass on the
  // transpose. Rows beyond the border repeat the edge row.
  auto vertical = [&kernel, radius](const FloatImage& in) {
    const int rows = static_cast<int>(in.rows());
    FloatImage result = FloatImage::Zero(in.rows(), in.cols());
    for (int v = 0; v < rows; ++v) {
      for (int i = -radius; i <= radius; ++i) result.row(v) += kernel[i + radius] * in.row(std::clamp(v + i, 0, rows - 1));
    }
    return result;
  };
  const FloatImage transposed = map.transpose();
  const FloatImage horizontal = vertical(transposed).transpose();
  FloatImage out = vertical(horizontal);
  return out;
}

std::vector<MapPeak> FindLocalMaxima(const FloatImage& map, int min_distance_px, float threshold, int max_peaks) {
  if (map.size() == 0) throw std::invalid_argument("FindLocalMaxima: empty map");
  if (min_distance_px < 1) {
    throw std::invalid_argument("FindLocalMaxima: min_distance " + std::to_string(min_distance_px) + " px < 1");
  }
  if (!map.allFinite()) {
    for (Eigen::Index v = 0; v < map.rows(); ++v) {
      for (Eigen::Index u = 0; u < map.cols(); ++u) {
        if (!std::isfinite(map(v, u))) {
          throw std::invalid_argument("FindLocalMaxima: non-finite value at pixel (" + std::to_string(u) + ", " +
                                      std::to_string(v) + ")");
        }
      }
    }
  }
  const FloatImage window_max = MaxFilter(map, min_distance_px);
  std::vector<MapPeak> candidates;
  for (Eigen::Index v = 0; v < map.rows(); ++v) {
    for (Eigen::Index u = 0; u < map.cols(); ++u) {
      const float value = map(v, u);
      if (value >= threshold && value == window_max(v, u)) {
        candidates.push_back({static_cast<int>(u), static_cast<int>(v), value});
      }
    }
  }
  // Stable: equal values keep row-major order.
  std::stable_sort(candidates.begin(), candidates.end(),
                   [](const MapPeak& a, const MapPeak& b) { return a.value > b.value; });
  std::vector<MapPeak> peaks;
  for (const MapPeak& c : candidates) {
    bool near = false;
    for (const MapPeak& p : peaks) {
      if (std::max(std::abs(c.u - p.u), std::abs(c.v - p.v)) < min_distance_px) {
        near = true;
        break;
      }
    }
    if (near) continue;
    peaks.push_back(c);
    if (max_peaks > 0 && static_cast<int>(peaks.size()) >= max_peaks) break;
  }
  return peaks;
}

}  // namespace tracepick::perception
