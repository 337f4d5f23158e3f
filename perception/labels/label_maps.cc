#include "tracepick/perception/labels/label_maps.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

namespace tracepick::perception {
namespace {

void CheckSize(const char* where, int width, int height) {
  if (width < 1 || height < 1) {
    std::ostringstream os;
    os << where << ": image size " << width << " x " << height << " must be at least 1 x 1";
    throw std::invalid_argument(os.str());
  }
}

bool PositiveFinite(double x) { return std::isfinite(x) && x > 0.0; }

}  // namespace

double SuctionDiscDiameters::For(LabelKind kind) const {
  switch (kind) {
    case LabelKind::kSuctionL: return suction_l_px;
    case LabelKind::kSuctionM: return suction_m_px;
    case LabelKind::kSuctionS: return suction_s_px;
    default: break;
  }
  throw std::invalid_argument(std::string("SuctionDiscDiameters::For: '") + LabelKindName(kind) +
                              "' is a grasp label, not a suction group");
}

SuctionDiscDiameters SuctionDiscDiameters::FromPadDiameters(double large_m, double medium_m,
                                                            double small_m, double depth_m,
                                                            double fx_px) {
  const double values[] = {large_m, medium_m, small_m, depth_m, fx_px};
  const char* names[] = {"large_m", "medium_m", "small_m", "depth_m", "fx_px"};
  for (int i = 0; i < 5; ++i) {
    if (!PositiveFinite(values[i])) {
      std::ostringstream os;
      os << "SuctionDiscDiameters::FromPadDiameters: " << names[i] << " = " << values[i]
         << " must be positive and finite";
      throw std::invalid_argument(os.str());
    }
  }
  const double px_per_m = fx_px / depth_m;
  return {large_m * px_per_m, medium_m * px_per_m, small_m * px_per_m};
}

LabelDisc SuctionDisc(const Eigen::Vector2d& uv, LabelKind kind,
                      const SuctionDiscDiameters& diameters) {
  return {uv.x(), uv.y(), 0.5 * diameters.For(kind)};
}

FloatImage RenderSuctionLabel(int width, int height, const std::vector<LabelDisc>& discs) {
  CheckSize("RenderSuctionLabel", width, height);
  FloatImage img = FloatImage::Zero(height, width);
  for (size_t i = 0; i < discs.size(); ++i) {
    const LabelDisc& d = discs[i];
    if (!d.allFinite() || d.z() < 0.0) {
      std::ostringstream os;
      os << "RenderSuctionLabel: disc " << i << " (u, v, r) = (" << d.transpose()
         << ") must be finite with r >= 0";
      throw std::invalid_argument(os.str());
    }
    const double r2 = d.z() * d.z();
    const int v0 = std::max(0, static_cast<int>(std::floor(d.y() - d.z())));
    const int v1 = std::min(height - 1, static_cast<int>(std::ceil(d.y() + d.z())));
    const int u0 = std::max(0, static_cast<int>(std::floor(d.x() - d.z())));
    const int u1 = std::min(width - 1, static_cast<int>(std::ceil(d.x() + d.z())));
    for (int v = v0; v <= v1; ++v) {
      for (int u = u0; u <= u1; ++u) {
        const double du = u - d.x(), dv = v - d.y();
        if (du * du + dv * dv <= r2) img(v, u) = 1.0f;
      }
    }
  }
  return img;
}

bool RectangleContains(const GraspRectangle& rect, const Eigen::Vector2d& uv) {
  const Eigen::Vector2d dir(std::cos(rect.theta), std::sin(rect.theta));
  const Eigen::Vector2d n(-dir.y(), dir.x());
  const Eigen::Vector2d d = uv - rect.center;
  constexpr double kEps = 1e-9;
  return std::abs(d.dot(dir)) <= 0.5 * rect.width + kEps &&
         std::abs(d.dot(n)) <= 0.5 * rect.height + kEps;
}

GraspLabelMaps RenderGraspLabels(int width, int height, const std::vector<GraspRectangle>& grasps,
                                 const GraspLabelConfig& config) {
  CheckSize("RenderGraspLabels", width, height);
  if (!PositiveFinite(config.max_width_px)) {
    std::ostringstream os;
    os << "RenderGraspLabels: max_width_px = " << config.max_width_px
       << " must be positive and finite";
    throw std::invalid_argument(os.str());
  }
  GraspLabelMaps m{FloatImage::Zero(height, width), FloatImage::Zero(height, width),
                   FloatImage::Zero(height, width), FloatImage::Zero(height, width)};
  for (size_t i = 0; i < grasps.size(); ++i) {
    GraspRectangle r = grasps[i];
    if (!r.center.allFinite() || !std::isfinite(r.theta) || !std::isfinite(r.width) ||
        !std::isfinite(r.height) || r.width < 0.0 || r.height < 0.0) {
      std::ostringstream os;
      os << "RenderGraspLabels: grasp " << i << " (center " << r.center.transpose() << ", theta "
         << r.theta << ", width " << r.width << ", height " << r.height
         << ") must be finite with width, height >= 0";
      throw std::invalid_argument(os.str());
    }
    const float s = static_cast<float>(std::sin(2.0 * r.theta));
    const float c = static_cast<float>(std::cos(2.0 * r.theta));
    const float w = static_cast<float>(std::clamp(r.width / config.max_width_px, 0.0, 1.0));
    GraspRectangle area = r;
    if (config.center_third_only) area.width = r.width / 3.0;
    const double reach = 0.5 * std::hypot(area.width, area.height) + 1.0;
    const int v0 = std::max(0, static_cast<int>(std::floor(r.center.y() - reach)));
    const int v1 = std::min(height - 1, static_cast<int>(std::ceil(r.center.y() + reach)));
    const int u0 = std::max(0, static_cast<int>(std::floor(r.center.x() - reach)));
    const int u1 = std::min(width - 1, static_cast<int>(std::ceil(r.center.x() + reach)));
    for (int v = v0; v <= v1; ++v) {
      for (int u = u0; u <= u1; ++u) {
        if (!RectangleContains(area, Eigen::Vector2d(u, v))) continue;
        m.quality(v, u) = 1.0f;
        m.sin2(v, u) = s;
        m.cos2(v, u) = c;
        m.width(v, u) = w;
      }
    }
  }
  return m;
}

double DecodeGraspAngle(double sin2, double cos2) {
  if (sin2 == 0.0 && cos2 == 0.0) return 0.0;
  return WrapGraspAngle(0.5 * std::atan2(sin2, cos2));
}

}  // namespace tracepick::perception
