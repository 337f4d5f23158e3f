#include "tracepick/perception/labels/grasp_rectangle.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>
#include <vector>

namespace tracepick::perception {
namespace {

constexpr double kPi = 3.14159265358979323846;

using Polygon = std::vector<Eigen::Vector2d>;

double Cross(const Eigen::Vector2d& a, const Eigen::Vector2d& b) { return a.x() * b.y() - a.y() * b.x(); }

double SignedArea(const Polygon& p) {
  double a = 0.0;
  for (size_t i = 0; i < p.size(); ++i) a += Cross(p[i], p[(i + 1) % p.size()]);
  return 0.5 * a;
}

// Sutherland-Hodgman: clips `subject` by the convex `clip` (both with positive signed area).
Polygon ClipConvex(const Polygon& subject, const Polygon& clip) {
  Polygon out = subject;
  for (size_t i = 0; i < clip.size() && !out.empty(); ++i) {
    const Eigen::Vector2d a = clip[i];
    const Eigen::Vector2d b = clip[(i + 1) % clip.size()];
    const Eigen::Vector2d e = b - a;
    Polygon in = std::move(out);
    out.clear();
    for (size_t j = 0; j < in.size(); ++j) {
      const Eigen::Vector2d p = in[j];
      const Eigen::Vector2d q = in[(j + 1) % in.size()];
      const double sp = Cross(e, p - a);
      const double sq = Cross(e, q - a);
      if (sp >= 0.0) out.push_back(p);
      if ((sp >= 0.0) != (sq >= 0.0)) {
        const double t = sp / (sp - sq);
        out.push_back(p + t * (q - p));
      }
    }
  }
  return out;
}

Polygon PositiveCorners(const GraspRectangle& r) {
  const auto c = r.Corners();
  Polygon p(c.begin(), c.end());
  if (SignedArea(p) < 0.0) std::reverse(p.begin(), p.end());
  return p;
}

}  // namespace

double WrapGraspAngle(double theta) {
  if (!std::isfinite(theta)) {
    std::ostringstream os;
    os << "WrapGraspAngle: angle " << theta << " is not finite";
    throw std::invalid_argument(os.str());
  }
  double t = std::fmod(theta + kPi / 2.0, kPi);
  if (t < 0.0) t += kPi;
  t -= kPi / 2.0;
  if (t >= kPi / 2.0) t -= kPi;  // fmod rounding
  return t;
}

GraspRectangle GraspRectangle::FromContactPoints(const Eigen::Vector2d& p1,
                                                 const Eigen::Vector2d& p2, double height) {
  if (!p1.allFinite() || !p2.allFinite() || !std::isfinite(height) || height < 0.0) {
    std::ostringstream os;
    os << "GraspRectangle::FromContactPoints: contact points (" << p1.transpose() << "), ("
       << p2.transpose() << ") and height " << height << " must be finite, height >= 0";
    throw std::invalid_argument(os.str());
  }
  const Eigen::Vector2d d = p2 - p1;
  if (d.norm() == 0.0) {
    std::ostringstream os;
    os << "GraspRectangle::FromContactPoints: both contact points are (" << p1.transpose()
       << "): a grasp needs two distinct points";
    throw std::invalid_argument(os.str());
  }
  GraspRectangle r;
  r.center = 0.5 * (p1 + p2);
  // Eq. 3.4: theta = arctan(slope); atan2 keeps x2 == x1 (vertical lines) finite.
  r.theta = WrapGraspAngle(std::atan2(d.y(), d.x()));
  r.width = d.norm();
  r.height = height;
  return r;
}

std::array<Eigen::Vector2d, 4> GraspRectangle::Corners() const {
  // Eq. 3.5/3.6 in one form: each contact point offset by +-d along the normal
  // n = (-sin theta, cos theta); both of the thesis's cases (positive and negative slope) reduce
  // to this.
  const Eigen::Vector2d dir(std::cos(theta), std::sin(theta));
  const Eigen::Vector2d n(-std::sin(theta), std::cos(theta));
  const Eigen::Vector2d a = center - 0.5 * width * dir;  // p1 side
  const Eigen::Vector2d b = center + 0.5 * width * dir;
  const double h = 0.5 * height;
  return {a - h * n, a + h * n, b + h * n, b - h * n};
}

double GraspRectangle::IoU(const GraspRectangle& other) const {
  const Polygon pa = PositiveCorners(*this);
  const Polygon pb = PositiveCorners(other);
  const double area_a = std::abs(SignedArea(pa));
  const double area_b = std::abs(SignedArea(pb));
  if (area_a == 0.0 || area_b == 0.0) return 0.0;
  const Polygon inter = ClipConvex(pa, pb);
  const double ai = inter.size() >= 3 ? std::abs(SignedArea(inter)) : 0.0;
  const double uni = area_a + area_b - ai;
  if (uni <= 0.0) return 0.0;
  return std::clamp(ai / uni, 0.0, 1.0);
}

double GraspRectangle::AngleDifference(const GraspRectangle& other) const {
  double d = std::fmod(std::abs(theta - other.theta), kPi);
  if (d > kPi / 2.0) d = kPi - d;
  return d;
}

}  // namespace tracepick::perception
