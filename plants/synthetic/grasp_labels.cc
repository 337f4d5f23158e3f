#include "tracepick/plants/synthetic/grasp_labels.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>

#include "tracepick/common/random_generator.h"

namespace tracepick::synthetic {
namespace {

struct Hit {
  double t{std::numeric_limits<double>::infinity()};
  int triangle{-1};
};

// Moller-Trumbore, nearest hit with t > t_min over the whole mesh (either side of a triangle).
Hit NearestHit(const TriangleMesh& mesh, const Eigen::Vector3d& o, const Eigen::Vector3d& d, double t_min) {
  Hit best;
  for (int i = 0; i < static_cast<int>(mesh.triangles.size()); ++i) {
    const Eigen::Vector3i& tri = mesh.triangles[i];
    const Eigen::Vector3d& a = mesh.vertices[tri[0]];
    const Eigen::Vector3d e1 = mesh.vertices[tri[1]] - a, e2 = mesh.vertices[tri[2]] - a;
    const Eigen::Vector3d p = d.cross(e2);
    const double det = e1.dot(p);
    if (std::abs(det) < 1e-15) continue;
    const Eigen::Vector3d s = o - a;
    const double u = s.dot(p) / det;
    if (u < 0.0 || u > 1.0) continue;
    const Eigen::Vector3d q = s.cross(e1);
    const double v = d.dot(q) / det;
    if (v < 0.0 || u + v > 1.0) continue;
    const double t = e2.dot(q) / det;
    if (t > t_min && t < best.t) best = Hit{t, i};
  }
  return best;
}

Eigen::Vector3d TriangleNormal(const TriangleMesh& mesh, int i) {
  const Eigen::Vector3i& t = mesh.triangles[i];
  return (mesh.vertices[t[1]] - mesh.vertices[t[0]]).cross(mesh.vertices[t[2]] - mesh.vertices[t[0]]).normalized();
}

// A unit vector within `half_angle` of `axis`, uniform over the cap's solid angle.
Eigen::Vector3d InCone(const Eigen::Vector3d& axis, double half_angle, RandomGenerator* rng) {
  const double cos_t = 1.0 - rng->Uniform() * (1.0 - std::cos(half_angle));
  const double sin_t = std::sqrt(std::max(0.0, 1.0 - cos_t * cos_t));
  const double phi = 2.0 * M_PI * rng->Uniform();
  const Eigen::Vector3d helper = std::abs(axis.x()) < 0.9 ? Eigen::Vector3d::UnitX() : Eigen::Vector3d::UnitY();
  const Eigen::Vector3d e1 = axis.cross(helper).normalized();
  const Eigen::Vector3d e2 = axis.cross(e1);
  return (cos_t * axis + sin_t * (std::cos(phi) * e1 + std::sin(phi) * e2)).normalized();
}

}  // namespace

void GraspLabelParams::Validate() const {
  std::ostringstream os;
  auto positive = [&](const char* name, double v) {
    if (!(v > 0.0) || !std::isfinite(v)) os << name << " = " << v << " must be finite and > 0; ";
  };
  positive("max_opening", max_opening);
  positive("finger_width", finger_width);
  positive("finger_thickness", finger_thickness);
  positive("finger_length", finger_length);
  positive("min_width", min_width);
  if (!(clearance >= 0.0) || !std::isfinite(clearance)) os << "clearance = " << clearance << " must be >= 0; ";
  if (!std::isfinite(friction)) os << "friction = " << friction << " must be finite; ";
  if (!(friction_margin > 0.0 && friction_margin <= 1.0)) {
    os << "friction_margin = " << friction_margin << " must be in (0, 1]; ";
  }
  if (candidates < 1) os << "candidates = " << candidates << " must be >= 1; ";
  if (!(min_spacing >= 0.0) || !std::isfinite(min_spacing)) os << "min_spacing = " << min_spacing << " must be >= 0; ";
  if (min_width + 2.0 * clearance > max_opening) {
    os << "min_width + 2 clearance = " << min_width + 2.0 * clearance << " exceeds max_opening = " << max_opening << "; ";
  }
  if (!os.str().empty()) throw std::invalid_argument("GraspLabelParams: " + os.str());
}

void GraspProjectionParams::Validate() const {
  std::ostringstream os;
  if (!(max_axis_tilt >= 0.0 && max_axis_tilt <= M_PI / 2)) {
    os << "max_axis_tilt = " << max_axis_tilt << " must be in [0, pi/2]; ";
  }
  if (!(tip_depth >= 0.0) || !std::isfinite(tip_depth)) os << "tip_depth = " << tip_depth << " must be >= 0; ";
  if (!(depth_tolerance > 0.0) || !std::isfinite(depth_tolerance)) {
    os << "depth_tolerance = " << depth_tolerance << " must be > 0; ";
  }
  if (max_grasps < 0) os << "max_grasps = " << max_grasps << " must be >= 0; ";
  if (!os.str().empty()) throw std::invalid_argument("GraspProjectionParams: " + os.str());
}

PartGraspLabels ComputeGraspLabels(const parts::PartType& part, const GraspLabelParams& params) {
  params.Validate();
  part.Validate();
  const TriangleMesh& mesh = part.visual_mesh;
  std::vector<double> cumulative;
  double total = 0.0;
  for (int i = 0; i < static_cast<int>(mesh.triangles.size()); ++i) {
    const Eigen::Vector3i& t = mesh.triangles[i];
    total += 0.5 * (mesh.vertices[t[1]] - mesh.vertices[t[0]]).cross(mesh.vertices[t[2]] - mesh.vertices[t[0]]).norm();
    cumulative.push_back(total);
  }
  PartGraspLabels out;
  out.part = part.name;
  if (!(total > 0.0)) return out;

  const double mu = params.friction >= 0.0 ? params.friction : part.friction;
  const double cone = params.friction_margin * std::atan(mu);
  const double cos_cone = std::cos(cone);
  RandomGenerator rng(params.seed);
  std::vector<GraspPair> accepted;
  for (int k = 0; k < params.candidates; ++k) {
    ++out.sampled;
    const double pick = rng.Uniform() * total;
    const int f = std::min(static_cast<int>(mesh.triangles.size()) - 1,
                           static_cast<int>(std::lower_bound(cumulative.begin(), cumulative.end(), pick) - cumulative.begin()));
    const Eigen::Vector3i& t = mesh.triangles[f];
    const Eigen::Vector3d &a = mesh.vertices[t[0]], &b = mesh.vertices[t[1]], &c = mesh.vertices[t[2]];
    double r1 = rng.Uniform(), r2 = rng.Uniform();
    if (r1 + r2 > 1.0) r1 = 1.0 - r1, r2 = 1.0 - r2;
    const Eigen::Vector3d p1 = a + r1 * (b - a) + r2 * (c - a);
    const Eigen::Vector3d n1 = TriangleNormal(mesh, f);
    // The closing direction from p1 into the part, inside p1's friction cone; where the ray
    // leaves the solid is the second contact.
    const Eigen::Vector3d d = cone > 0.0 ? InCone(-n1, cone, &rng) : Eigen::Vector3d(-n1);
    const Hit hit = NearestHit(mesh, p1, d, 1e-7);
    if (hit.triangle < 0) continue;  // an open mesh edge: no second contact
    const Eigen::Vector3d n2 = TriangleNormal(mesh, hit.triangle);
    if (n2.dot(d) <= 0.0) continue;  // entering, not leaving: not a closed solid here
    const double w = hit.t;
    if (w < params.min_width) continue;
    if (w + 2.0 * params.clearance > params.max_opening) {
      ++out.too_wide;
      continue;
    }
    // The finger at p2 pushes along -d: -d must lie within the cone around the inward normal -n2.
    if (n2.dot(d) < cos_cone - 1e-12) {
      ++out.outside_cone;
      continue;
    }
    GraspPair pair;
    pair.p1_P = p1;
    pair.p2_P = p1 + w * d;
    pair.n1_P = n1;
    pair.n2_P = n2;
    const Eigen::Vector3d to_com = -p1;
    pair.com_offset = (to_com - to_com.dot(d) * d).norm();
    accepted.push_back(pair);
  }
  std::stable_sort(accepted.begin(), accepted.end(),
                   [](const GraspPair& x, const GraspPair& y) { return x.com_offset < y.com_offset; });
  const double cos_axis = std::cos(10.0 * M_PI / 180.0);
  for (const GraspPair& g : accepted) {
    bool near = false;
    const Eigen::Vector3d centre = 0.5 * (g.p1_P + g.p2_P);
    for (const GraspPair& kept : out.pairs) {
      if ((0.5 * (kept.p1_P + kept.p2_P) - centre).norm() < params.min_spacing &&
          std::abs(kept.axis().dot(g.axis())) > cos_axis) {
        near = true;
        break;
      }
    }
    if (!near) out.pairs.push_back(g);
  }
  return out;
}

std::vector<perception::LabelMeShape> ProjectGraspLabels(const PartGraspLabels& labels, const GraspLabelParams& jaw,
                                                         std::int32_t part_id, const Eigen::Isometry3d& X_WP,
                                                         const Eigen::Isometry3d& X_WC,
                                                         const perception::CameraIntrinsics& K,
                                                         const perception::DepthImage& depth,
                                                         const perception::LabelImage& ids,
                                                         const GraspProjectionParams& params) {
  params.Validate();
  jaw.Validate();
  if (depth.width() != K.width() || depth.height() != K.height() || ids.width() != K.width() ||
      ids.height() != K.height()) {
    std::ostringstream os;
    os << "ProjectGraspLabels: depth " << depth.width() << "x" << depth.height() << " and ids " << ids.width() << "x"
       << ids.height() << " must both be the intrinsics' " << K.width() << "x" << K.height();
    throw std::invalid_argument(os.str());
  }
  const Eigen::Isometry3d X_CP = X_WC.inverse() * X_WP;
  const double sin_tilt = std::sin(params.max_axis_tilt);
  auto pixel = [&](const Eigen::Vector3d& p_C, int* u, int* v) {
    const perception::PixelProjection proj = K.Project(p_C);
    if (!proj.ok()) return false;
    *u = static_cast<int>(std::lround(proj.uv.x()));
    *v = static_cast<int>(std::lround(proj.uv.y()));
    return *u >= 0 && *v >= 0 && *u < K.width() && *v < K.height();
  };
  // Nothing rendered in front of p_C (free space for a finger coming down the view axis).
  auto free_at = [&](const Eigen::Vector3d& p_C) {
    int u = 0, v = 0;
    if (!pixel(p_C, &u, &v)) return false;  // cannot be checked: not free
    const float z = depth(u, v);
    return z <= 0.0f || z >= p_C.z() - params.depth_tolerance;
  };
  std::vector<perception::LabelMeShape> shapes;
  for (const GraspPair& g : labels.pairs) {
    if (static_cast<int>(shapes.size()) >= params.max_grasps) break;
    const Eigen::Vector3d p1 = X_CP * g.p1_P, p2 = X_CP * g.p2_P;
    const Eigen::Vector3d d = (p2 - p1).normalized();
    if (std::abs(d.z()) > sin_tilt) continue;  // the jaw closes across the view axis
    int u = 0, v = 0;
    if (!pixel(p1, &u, &v) || !pixel(p2, &u, &v)) continue;
    if (!pixel(0.5 * (p1 + p2), &u, &v) || ids(u, v) != part_id) continue;  // another part covers it
    const Eigen::Vector3d x = Eigen::Vector3d(d.x(), d.y(), 0.0).normalized();
    const Eigen::Vector3d y = Eigen::Vector3d::UnitZ().cross(x);
    const double tip_z = std::max(p1.z(), p2.z()) + params.tip_depth;
    bool free = true;
    for (int finger = 0; finger < 2 && free; ++finger) {
      const Eigen::Vector3d& contact = finger == 0 ? p1 : p2;
      const double outward = finger == 0 ? -1.0 : 1.0;
      for (double s : {0.0, 0.5, 1.0}) {
        for (double t : {-1.0, -0.5, 0.0, 0.5, 1.0}) {
          Eigen::Vector3d q = contact + outward * (jaw.clearance + s * jaw.finger_thickness) * x + t * 0.5 * jaw.finger_width * y;
          // Tip, contact and the finger's top: the column a finger sweeps coming down the view
          // axis (nothing may be rendered in front of it).
          for (double z : {tip_z, contact.z(), tip_z - jaw.finger_length}) {
            q.z() = z;
            if (!free_at(q)) {
              free = false;
              break;
            }
          }
          if (!free) break;
        }
        if (!free) break;
      }
    }
    if (!free) continue;
    const perception::PixelProjection a = K.Project(p1), b = K.Project(p2);
    if ((a.uv - b.uv).norm() < 1.0) continue;  // LabelMe lines need two distinct points
    perception::LabelMeShape shape;
    shape.label = perception::LabelKind::kGraspO;
    shape.points = {a.uv, b.uv};
    shapes.push_back(shape);
  }
  return shapes;
}

}  // namespace tracepick::synthetic
