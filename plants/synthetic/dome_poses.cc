#include "tracepick/plants/synthetic/dome_poses.h"

#include <cmath>
#include <sstream>
#include <stdexcept>

namespace tracepick::synthetic {

void DomeParams::Validate() const {
  std::ostringstream os;
  auto positive = [&](const char* name, double v) {
    if (!(std::isfinite(v) && v > 0)) os << name << " = " << v << " must be finite and > 0; ";
  };
  positive("a", a);
  positive("b", b);
  positive("c", c);
  if (!centre.allFinite()) os << "centre is not finite; ";
  if (!(zenith_min >= 0 && zenith_max <= M_PI && zenith_min <= zenith_max)) {
    os << "zenith range [" << zenith_min << ", " << zenith_max << "] must lie in [0, pi] with min <= max; ";
  }
  if (!(std::isfinite(azimuth_min) && std::isfinite(azimuth_max) && azimuth_min <= azimuth_max)) {
    os << "azimuth range [" << azimuth_min << ", " << azimuth_max << "] must be finite with min <= max; ";
  }
  if (zenith_steps < 1) os << "zenith_steps = " << zenith_steps << " must be >= 1; ";
  if (azimuth_steps < 1) os << "azimuth_steps = " << azimuth_steps << " must be >= 1; ";
  if (!os.str().empty()) throw std::invalid_argument("DomeParams: " + os.str());
}

std::vector<Eigen::Isometry3d> DomePoses(const DomeParams& p) {
  p.Validate();
  const bool full_turn = p.azimuth_max - p.azimuth_min >= 2.0 * M_PI - 1e-12;
  const int az_div = full_turn ? p.azimuth_steps : std::max(1, p.azimuth_steps - 1);
  const int ze_div = std::max(1, p.zenith_steps - 1);
  std::vector<Eigen::Isometry3d> poses;
  poses.reserve(static_cast<size_t>(p.zenith_steps) * p.azimuth_steps);
  for (int i = 0; i < p.zenith_steps; ++i) {
    const double theta = p.zenith_steps == 1 ? p.zenith_min : p.zenith_min + (p.zenith_max - p.zenith_min) * i / ze_div;
    for (int j = 0; j < p.azimuth_steps; ++j) {
      const double phi = p.azimuth_steps == 1 ? p.azimuth_min : p.azimuth_min + (p.azimuth_max - p.azimuth_min) * j / az_div;
      const Eigen::Vector3d position = p.centre + Eigen::Vector3d(p.a * std::sin(theta) * std::sin(phi),
                                                                  -p.b * std::sin(theta) * std::cos(phi),
                                                                  p.c * std::cos(theta));
      const Eigen::Vector3d z = (p.centre - position).normalized();
      // The azimuth tangent, made orthogonal to z (exactly orthogonal on a sphere already).
      Eigen::Vector3d x(std::cos(phi), std::sin(phi), 0.0);
      x = (x - x.dot(z) * z).normalized();
      Eigen::Isometry3d X_WC = Eigen::Isometry3d::Identity();
      X_WC.linear().col(0) = x;
      X_WC.linear().col(1) = z.cross(x);
      X_WC.linear().col(2) = z;
      X_WC.translation() = position;
      poses.push_back(X_WC);
    }
  }
  return poses;
}

}  // namespace tracepick::synthetic
