#include "tracepick/systems/pick/depth_clearance.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>

namespace tracepick::pick {
namespace {

// Points on [-half, half] at most `spacing` apart, both ends included.
std::vector<double> Steps(double half, double spacing) {
  const int n = std::max(1, static_cast<int>(std::ceil(2.0 * half / spacing)));
  std::vector<double> out;
  for (int i = 0; i <= n; ++i) out.push_back(-half + 2.0 * half * i / n);
  return out;
}

// Samples on the surface of one collision shape, in the shape's frame G.
std::vector<Eigen::Vector3d> SampleSurface(const motion::Geometry& g, double spacing) {
  std::vector<Eigen::Vector3d> points;
  switch (g.type) {
    case motion::GeometryType::kBox: {
      const Eigen::Vector3d h = 0.5 * g.box_size;
      for (int axis = 0; axis < 3; ++axis) {
        const int a = (axis + 1) % 3, b = (axis + 2) % 3;
        for (const double side : {-1.0, 1.0}) {
          for (const double s : Steps(h[a], spacing)) {
            for (const double t : Steps(h[b], spacing)) {
              Eigen::Vector3d p;
              p[axis] = side * h[axis];
              p[a] = s;
              p[b] = t;
              points.push_back(p);
            }
          }
        }
      }
      break;
    }
    case motion::GeometryType::kCylinder: {
      const int around = std::max(6, static_cast<int>(std::ceil(2.0 * M_PI * g.radius / spacing)));
      for (const double z : Steps(0.5 * g.length, spacing)) {
        for (int k = 0; k < around; ++k) {
          const double a = 2.0 * M_PI * k / around;
          points.emplace_back(g.radius * std::cos(a), g.radius * std::sin(a), z);
        }
      }
      for (const double z : {-0.5 * g.length, 0.5 * g.length}) {  // the caps, ring by ring
        points.emplace_back(0.0, 0.0, z);
        for (double r = spacing; r < g.radius; r += spacing) {
          const int n = std::max(6, static_cast<int>(std::ceil(2.0 * M_PI * r / spacing)));
          for (int k = 0; k < n; ++k) {
            points.emplace_back(r * std::cos(2.0 * M_PI * k / n), r * std::sin(2.0 * M_PI * k / n), z);
          }
        }
      }
      break;
    }
    case motion::GeometryType::kSphere: {
      // A Fibonacci sphere: evenly spread points.
      const int n = std::max(8, static_cast<int>(std::ceil(4.0 * M_PI * g.radius * g.radius / (spacing * spacing))));
      for (int i = 0; i < n; ++i) {
        const double z = 1.0 - 2.0 * (i + 0.5) / n, r = std::sqrt(1.0 - z * z), a = i * M_PI * (3.0 - std::sqrt(5.0));
        points.emplace_back(g.radius * r * std::cos(a), g.radius * r * std::sin(a), g.radius * z);
      }
      break;
    }
    case motion::GeometryType::kMesh:
      break;  // refused by the constructor
  }
  return points;
}

// The median of the valid depths of (u, v) and its 4 neighbours (DepthImage::MedianDepth(u, v, 1)
// without its allocation: this runs for every sample of every checked configuration).
float MedianOfCross(const perception::DepthImage& depth, int u, int v) {
  float values[5];
  int n = 0;
  const int du[5] = {0, -1, 1, 0, 0}, dv[5] = {0, 0, 0, -1, 1};
  for (int k = 0; k < 5; ++k) {
    const int i = u + du[k], j = v + dv[k];
    if (depth.Contains(i, j) && depth.IsValid(i, j)) values[n++] = depth(i, j);
  }
  if (n == 0) return 0.0f;
  // Insertion sort of at most 5 values (std::sort here drew a false -Warray-bounds from GCC 12).
  for (int i = 1; i < n; ++i) {
    for (int j = i; j > 0 && values[j] < values[j - 1]; --j) std::swap(values[j], values[j - 1]);
  }
  return values[n / 2];
}

// The smallest valid depth within `radius` px of (u, v), or 0 when there is none.
float NearestAround(const perception::DepthImage& depth, int u, int v, int radius) {
  float nearest = 0.0f;
  for (int j = std::max(0, v - radius); j <= std::min(depth.height() - 1, v + radius); ++j) {
    for (int i = std::max(0, u - radius); i <= std::min(depth.width() - 1, u + radius); ++i) {
      if (depth.IsValid(i, j) && (nearest == 0.0f || depth(i, j) < nearest)) nearest = depth(i, j);
    }
  }
  return nearest;
}

}  // namespace

void DepthClearanceOptions::Validate() const {
  if (root_link.empty()) throw std::invalid_argument("DepthClearanceOptions: root_link is empty");
  if (!(sample_spacing >= 0.001 && sample_spacing <= 0.05)) {
    throw std::invalid_argument("DepthClearanceOptions: sample_spacing must be in [0.001, 0.05] m, got " +
                                std::to_string(sample_spacing));
  }
  if (hole_radius_px < 0 || hole_radius_px > 50) {
    throw std::invalid_argument("DepthClearanceOptions: hole_radius_px must be in [0, 50], got " +
                                std::to_string(hole_radius_px));
  }
  if (!(margin >= 0.0 && margin <= 0.05)) {
    throw std::invalid_argument("DepthClearanceOptions: margin must be in [0, 0.05] m, got " + std::to_string(margin));
  }
}

std::string DepthClearanceResult::Describe() const {
  if (clear) return "clear";
  char buffer[160];
  std::snprintf(buffer, sizeof(buffer), "%s would be %.1f mm inside the scene the camera saw (pixel %.0f, %.0f)",
                link.c_str(), depth_behind * 1000.0, pixel.x(), pixel.y());
  return buffer;
}

DepthClearanceChecker::DepthClearanceChecker(const motion::RobotModel& model, DepthClearanceOptions options)
    : options_(std::move(options)), poses_(model) {
  options_.Validate();
  if (!model.HasLink(options_.root_link)) {
    throw std::invalid_argument("DepthClearanceChecker: the robot model '" + model.name() + "' has no link '" +
                                options_.root_link + "'");
  }
  for (const motion::RobotLink& link : model.links()) {
    if (link.name != options_.root_link && !model.IsAncestor(options_.root_link, link.name)) continue;
    for (const motion::Shape& shape : link.collisions) {
      if (shape.geometry.type == motion::GeometryType::kMesh) {
        throw std::invalid_argument("DepthClearanceChecker: link '" + link.name +
                                    "' has a mesh collision shape; only boxes, cylinders and spheres are sampled");
      }
      const int index = poses_.GetLinkIndex(link.name);
      const std::optional<plants::PadSize> pad = plants::PadOfCollision(shape.name);
      for (const Eigen::Vector3d& p_G : SampleSurface(shape.geometry, options_.sample_spacing)) {
        samples_.push_back({index, shape.X_LG * p_G, pad});
      }
    }
  }
  if (samples_.empty()) {
    throw std::invalid_argument("DepthClearanceChecker: link '" + options_.root_link +
                                "' and the links it carries have no collision shapes");
  }
}

DepthClearanceResult DepthClearanceChecker::Check(const Eigen::VectorXd& q, const plants::CameraFrame& frame,
                                                  std::optional<plants::PadSize> pad) const {
  DepthClearanceResult result;
  const perception::DepthImage& depth = frame.depth;
  if (depth.width() <= 1 || depth.CountValid() == 0) return result;
  const std::vector<Eigen::Isometry3d> X_RL = poses_.CalcPoses(q);
  const Eigen::Isometry3d X_CR = frame.X_RC.inverse();
  for (const Sample& sample : samples_) {
    if (pad && sample.pad && *sample.pad != *pad) continue;  // another cup, not on the gripper
    const Eigen::Vector3d p_C = X_CR * (X_RL[sample.link] * sample.p_L);
    if (!(p_C.z() > 0.0)) continue;
    const perception::PixelProjection pixel = frame.intrinsics.Project(p_C);
    if (!pixel.ok()) continue;
    const int u = static_cast<int>(std::lround(pixel.uv.x())), v = static_cast<int>(std::lround(pixel.uv.y()));
    if (!depth.Contains(u, v)) continue;
    // The median of the pixel and its 4 neighbours: a lone speckle or flying pixel at an edge is
    // not an obstacle. A hole (no depth: the stereo shadow beside a part's edge, a steep face)
    // takes the nearest surface around it, as a hole at an edge hides that part's side.
    float seen = MedianOfCross(depth, u, v);
    if (!(seen > 0.0f)) seen = NearestAround(depth, u, v, options_.hole_radius_px);
    if (!(seen > 0.0f) || !std::isfinite(seen)) continue;
    const double behind = p_C.z() - seen;
    if (behind > options_.margin && behind > result.depth_behind) {
      result.clear = false;
      result.depth_behind = behind;
      result.link = poses_.link_names()[static_cast<std::size_t>(sample.link)];
      result.pixel = pixel.uv;
    }
  }
  return result;
}

}  // namespace tracepick::pick
