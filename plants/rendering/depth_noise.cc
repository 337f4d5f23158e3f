#include "tracepick/plants/rendering/depth_noise.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

namespace tracepick::rendering {
namespace {

void Fail(const std::string& field, double value, const std::string& rule) {
  throw std::invalid_argument("DepthNoiseParams." + field + " = " + std::to_string(value) + ": " + rule);
}

void CheckParams(const DepthNoiseParams& p) {
  if (!(p.baseline > 0.0) || !std::isfinite(p.baseline)) Fail("baseline", p.baseline, "must be positive and finite (m)");
  if (!(p.subpixel >= 0.0) || !std::isfinite(p.subpixel)) Fail("subpixel", p.subpixel, "must be >= 0 and finite (px)");
  if (!(p.min_range >= 0.0) || !std::isfinite(p.min_range)) Fail("min_range", p.min_range, "must be >= 0 and finite (m)");
  if (std::isnan(p.edge_jump)) Fail("edge_jump", p.edge_jump, "must not be NaN (<= 0 or inf disables)");
  if (p.edge_width < 0 || p.edge_width > 1000) Fail("edge_width", p.edge_width, "must lie in [0, 1000] px");
  if (!(p.dropout >= 0.0 && p.dropout <= 1.0)) Fail("dropout", p.dropout, "must lie in [0, 1]");
  if (!(p.depth_unit >= 0.0) || !std::isfinite(p.depth_unit)) Fail("depth_unit", p.depth_unit, "must be >= 0 and finite (m)");
}

// Grows the marked pixels by `radius` in the Chebyshev metric (a square max filter, separable).
void Dilate(int width, int height, int radius, std::vector<std::uint8_t>* mask) {
  if (radius <= 0) return;
  std::vector<std::uint8_t> tmp(mask->size(), 0);
  const std::vector<std::uint8_t>& m = *mask;
  for (int v = 0; v < height; ++v) {
    const size_t row = static_cast<size_t>(v) * width;
    for (int u = 0; u < width; ++u) {
      if (!m[row + u]) continue;
      const int lo = std::max(0, u - radius), hi = std::min(width - 1, u + radius);
      std::fill(tmp.begin() + row + lo, tmp.begin() + row + hi + 1, std::uint8_t{1});
    }
  }
  std::fill(mask->begin(), mask->end(), std::uint8_t{0});
  for (int v = 0; v < height; ++v) {
    const size_t row = static_cast<size_t>(v) * width;
    for (int u = 0; u < width; ++u) {
      if (!tmp[row + u]) continue;
      const int lo = std::max(0, v - radius), hi = std::min(height - 1, v + radius);
      for (int k = lo; k <= hi; ++k) (*mask)[static_cast<size_t>(k) * width + u] = 1;
    }
  }
}

// Standard normal samples by the ziggurat method (Marsaglia & Tsang 2000, 128 layers; r and V are
// their constants): ~1 draw of the 64-bit generator per sample and no log/sqrt in 99% of cases,
// ~4x faster than std::normal_distribution, which matters at 1280 x 720 per frame. The layer index,
// the sign and the abscissa come from disjoint bits of one draw (Doornik 2005 warns against reusing
// bits), so the samples are a pure function of the generator's state.
class ZigguratNormal {
 public:
  ZigguratNormal() {
    const double f_r = std::exp(-0.5 * kR * kR);
    x_[0] = kV / f_r;  // the base layer's virtual width: its area (with the tail) is V
    x_[1] = kR;
    for (int i = 1; i < kLayers - 1; ++i) {
      const double y = std::exp(-0.5 * x_[i] * x_[i]) + kV / x_[i];
      x_[i + 1] = y < 1.0 ? std::sqrt(-2.0 * std::log(y)) : 0.0;
    }
    x_[kLayers] = 0.0;
    for (int i = 0; i <= kLayers; ++i) f_[i] = std::exp(-0.5 * x_[i] * x_[i]);
  }

  double operator()(RandomGenerator& rng) const {
    for (;;) {
      const std::uint64_t bits = rng();
      const int i = static_cast<int>(bits & (kLayers - 1));
      const double sign = (bits & kLayers) ? -1.0 : 1.0;
      const double u = static_cast<double>(bits >> 11) * 0x1.0p-53;
      const double x = u * x_[i];
      if (x < x_[i + 1]) return sign * x;  // inside the part of the layer under the curve
      if (i == 0) return sign * Tail(rng);
      const double y = f_[i] + Uniform(rng) * (f_[i + 1] - f_[i]);
      if (y < std::exp(-0.5 * x * x)) return sign * x;
    }
  }

 private:
  static constexpr int kLayers = 128;
  static constexpr double kR = 3.442619855899;
  static constexpr double kV = 9.91256303526217e-3;

  static double Uniform(RandomGenerator& rng) { return (static_cast<double>(rng() >> 11) + 0.5) * 0x1.0p-53; }
  // Marsaglia's tail sampler beyond r.
  static double Tail(RandomGenerator& rng) {
    for (;;) {
      const double x = -std::log(Uniform(rng)) / kR;
      const double y = -std::log(Uniform(rng));
      if (2.0 * y >= x * x) return kR + x;
    }
  }

  double x_[kLayers + 1];
  double f_[kLayers + 1];
};

}  // namespace

void ApplyDepthNoise(const DepthNoiseParams& p, const perception::CameraIntrinsics& K,
                     RandomGenerator* rng, perception::DepthImage* depth) {
  if (rng == nullptr) throw std::invalid_argument("ApplyDepthNoise: rng is null");
  if (depth == nullptr) throw std::invalid_argument("ApplyDepthNoise: depth is null");
  CheckParams(p);
  if (depth->width() != K.width() || depth->height() != K.height()) {
    throw std::invalid_argument("ApplyDepthNoise: depth image is " + std::to_string(depth->width()) + "x" +
                                std::to_string(depth->height()) + " but the intrinsics are " +
                                std::to_string(K.width()) + "x" + std::to_string(K.height()));
  }
  if (!p.enabled) return;

  const int W = depth->width(), H = depth->height();
  perception::DepthImage::Matrix& z = depth->mutable_data();
  std::vector<std::uint8_t> invalid(static_cast<size_t>(W) * H, 0);

  // Stereo matching fails across occlusion boundaries: both sides of a jump in the clean depth.
  if (p.edge_jump > 0.0 && std::isfinite(p.edge_jump)) {
    const float jump = static_cast<float>(p.edge_jump);
    for (int v = 0; v < H; ++v) {
      for (int u = 0; u < W; ++u) {
        const float d = z(v, u);
        if (!(d > 0.0f)) continue;
        if (u + 1 < W) {
          const float r = z(v, u + 1);
          if (r > 0.0f && std::abs(r - d) > jump) invalid[v * W + u] = invalid[v * W + u + 1] = 1;
        }
        if (v + 1 < H) {
          const float b = z(v + 1, u);
          if (b > 0.0f && std::abs(b - d) > jump) invalid[v * W + u] = invalid[(v + 1) * W + u] = 1;
        }
      }
    }
    Dilate(W, H, p.edge_width, &invalid);
  }

  // sigma_z = subpixel z^2 / (f B), with f the focal length along the baseline (x) in px.
  const double k_sigma = p.subpixel / (K.fx() * p.baseline);
  static const ZigguratNormal normal;
  const auto uniform = [rng]() { return static_cast<double>((*rng)() >> 11) * 0x1.0p-53; };
  for (int v = 0; v < H; ++v) {
    for (int u = 0; u < W; ++u) {
      float& d = z(v, u);
      if (!(d > 0.0f) || !std::isfinite(d)) {
        d = 0.0f;
        continue;
      }
      if (invalid[static_cast<size_t>(v) * W + u] || d < p.min_range) {
        d = 0.0f;
        continue;
      }
      double noisy = d + k_sigma * static_cast<double>(d) * d * normal(*rng);
      if (p.dropout > 0.0 && uniform() < p.dropout) noisy = 0.0;
      if (p.depth_unit > 0.0) noisy = std::round(noisy / p.depth_unit) * p.depth_unit;
      d = (noisy > 0.0 && std::isfinite(noisy)) ? static_cast<float>(noisy) : 0.0f;
    }
  }
}

}  // namespace tracepick::rendering
