#include "tracepick/perception/surface_region.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace tracepick::perception {

void SurfaceRegionOptions::Validate() const {
  if (!(max_step > 0.0f) || !std::isfinite(max_step)) {
    throw std::invalid_argument("SurfaceRegionOptions: max_step must be positive and finite, got " +
                                std::to_string(max_step));
  }
  if (max_radius_px < 0) {
    throw std::invalid_argument("SurfaceRegionOptions: max_radius_px must be >= 0, got " + std::to_string(max_radius_px));
  }
}

SurfaceRegion::SurfaceRegion(const DepthImage& depth, int u, int v, const SurfaceRegionOptions& options) {
  options.Validate();
  centroid_ = Eigen::Vector2d(u, v);
  if (!depth.IsValid(u, v)) return;
  u0_ = std::max(0, u - options.max_radius_px);
  v0_ = std::max(0, v - options.max_radius_px);
  width_ = std::min(depth.width(), u + options.max_radius_px + 1) - u0_;
  height_ = std::min(depth.height(), v + options.max_radius_px + 1) - v0_;
  mask_.assign(static_cast<std::size_t>(width_) * height_, 0);
  auto index = [&](int uu, int vv) { return static_cast<std::size_t>(vv - v0_) * width_ + (uu - u0_); };
  // Breadth-first flood fill; the queue holds window pixels already marked.
  std::vector<Eigen::Vector2i> queue{{u, v}};
  mask_[index(u, v)] = 1;
  double su = 0.0, sv = 0.0;
  for (std::size_t head = 0; head < queue.size(); ++head) {
    const Eigen::Vector2i p = queue[head];
    su += p.x();
    sv += p.y();
    const float d = depth(p.x(), p.y());
    static constexpr int kDu[4] = {1, -1, 0, 0}, kDv[4] = {0, 0, 1, -1};
    for (int k = 0; k < 4; ++k) {
      const int nu = p.x() + kDu[k], nv = p.y() + kDv[k];
      if (nu < u0_ || nv < v0_ || nu >= u0_ + width_ || nv >= v0_ + height_) continue;
      std::uint8_t& seen = mask_[index(nu, nv)];
      if (seen || !depth.IsValid(nu, nv) || std::abs(depth(nu, nv) - d) > options.max_step) continue;
      seen = 1;
      queue.emplace_back(nu, nv);
    }
  }
  count_ = static_cast<int>(queue.size());
  centroid_ = Eigen::Vector2d(su / count_, sv / count_);
}

bool SurfaceRegion::Contains(int u, int v) const {
  if (u < u0_ || v < v0_ || u >= u0_ + width_ || v >= v0_ + height_) return false;
  return mask_[static_cast<std::size_t>(v - v0_) * width_ + (u - u0_)] != 0;
}

}  // namespace tracepick::perception
