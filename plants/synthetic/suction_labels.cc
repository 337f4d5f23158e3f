#include "tracepick/plants/synthetic/suction_labels.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include "tracepick/common/frames.h"
#include "tracepick/common/random_generator.h"
#include "tracepick/plants/bullet/suction_seal.h"

namespace tracepick::synthetic {
namespace {

constexpr plants::PadSize kPads[] = {plants::PadSize::kLarge, plants::PadSize::kMedium, plants::PadSize::kSmall};

// Moller-Trumbore: whether the ray o + t d (t > 0) hits triangle (a, b, c) from either side.
bool RayHitsTriangle(const Eigen::Vector3d& o, const Eigen::Vector3d& d, const Eigen::Vector3d& a,
                     const Eigen::Vector3d& b, const Eigen::Vector3d& c) {
  const Eigen::Vector3d e1 = b - a, e2 = c - a;
  const Eigen::Vector3d p = d.cross(e2);
  const double det = e1.dot(p);
  if (std::abs(det) < 1e-18) return false;
  const double inv = 1.0 / det;
  const Eigen::Vector3d s = o - a;
  const double u = s.dot(p) * inv;
  if (u < 0.0 || u > 1.0) return false;
  const Eigen::Vector3d q = s.cross(e1);
  const double v = d.dot(q) * inv;
  if (v < 0.0 || u + v > 1.0) return false;
  return e2.dot(q) * inv > 0.0;
}

bool RayHitsMesh(const TriangleMesh& mesh, const Eigen::Vector3d& o, const Eigen::Vector3d& d) {
  for (const Eigen::Vector3i& t : mesh.triangles) {
    if (RayHitsTriangle(o, d, mesh.vertices[t[0]], mesh.vertices[t[1]], mesh.vertices[t[2]])) return true;
  }
  return false;
}

// A pad frame D at the contact p with +z_D = -n (into the part).
Eigen::Isometry3d PadFrame(const Eigen::Vector3d& p, const Eigen::Vector3d& n) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear() = RotationWithZAxis(-n);
  X.translation() = p;
  return X;
}

}  // namespace

void SuctionLabelParams::Validate() const {
  std::ostringstream os;
  if (candidates < 1) os << "candidates = " << candidates << " must be >= 1; ";
  if (!(load_margin > 0 && load_margin <= 1)) os << "load_margin = " << load_margin << " must be in (0, 1]; ";
  if (!(std::isfinite(max_pressure_difference) && max_pressure_difference > 0)) {
    os << "max_pressure_difference = " << max_pressure_difference << " must be finite and > 0; ";
  }
  if (module_strength < 1 || module_strength > 255) os << "module_strength = " << module_strength << " must be in 1 - 255; ";
  if (!(std::isfinite(gravity) && gravity > 0)) os << "gravity = " << gravity << " must be finite and > 0; ";
  if (!(std::isfinite(approach_clearance) && approach_clearance > 0)) {
    os << "approach_clearance = " << approach_clearance << " must be finite and > 0; ";
  }
  if (approach_rays < 3) os << "approach_rays = " << approach_rays << " must be >= 3; ";
  if (!(std::isfinite(min_spacing) && min_spacing >= 0)) os << "min_spacing = " << min_spacing << " must be finite and >= 0; ";
  if (!os.str().empty()) throw std::invalid_argument("SuctionLabelParams: " + os.str());
}

int PartSuctionLabels::CountFor(plants::PadSize pad) const {
  return static_cast<int>(std::count_if(points.begin(), points.end(), [&](const SuctionPoint& s) { return s.pad == pad; }));
}

perception::LabelKind SuctionLabelKind(plants::PadSize pad) {
  switch (pad) {
    case plants::PadSize::kLarge: return perception::LabelKind::kSuctionL;
    case plants::PadSize::kMedium: return perception::LabelKind::kSuctionM;
    case plants::PadSize::kSmall: return perception::LabelKind::kSuctionS;
  }
  throw std::invalid_argument("SuctionLabelKind: unknown pad size");
}

PartSuctionLabels ComputeSuctionLabels(const parts::PartType& part, const SuctionLabelParams& params) {
  params.Validate();
  part.Validate();
  const TriangleMesh& mesh = part.visual_mesh;
  // Area-weighted triangle choice (over the allowed faces).
  std::vector<double> cumulative;
  std::vector<int> faces;
  double total = 0.0;
  for (int i = 0; i < static_cast<int>(mesh.triangles.size()); ++i) {
    const Eigen::Vector3i& t = mesh.triangles[i];
    const Eigen::Vector3d cross = (mesh.vertices[t[1]] - mesh.vertices[t[0]]).cross(mesh.vertices[t[2]] - mesh.vertices[t[0]]);
    const double area = 0.5 * cross.norm();
    if (area <= 0.0 || (params.up_facing_only && cross.z() <= 0.0)) continue;
    total += area;
    cumulative.push_back(total);
    faces.push_back(i);
  }
  PartSuctionLabels out;
  out.part = part.name;
  if (faces.empty()) return out;

  RandomGenerator rng(params.seed);
  const double weight = part.mass * params.gravity;
  std::vector<SuctionPoint> accepted;
  for (int k = 0; k < params.candidates; ++k) {
    const double pick = rng.Uniform() * total;
    const size_t f = std::min(faces.size() - 1,
                              static_cast<size_t>(std::lower_bound(cumulative.begin(), cumulative.end(), pick) - cumulative.begin()));
    const Eigen::Vector3i& t = mesh.triangles[faces[f]];
    const Eigen::Vector3d &a = mesh.vertices[t[0]], &b = mesh.vertices[t[1]], &c = mesh.vertices[t[2]];
    double r1 = rng.Uniform(), r2 = rng.Uniform();
    if (r1 + r2 > 1.0) {
      r1 = 1.0 - r1;
      r2 = 1.0 - r2;
    }
    const Eigen::Vector3d p = a + r1 * (b - a) + r2 * (c - a);
    const Eigen::Vector3d n = (b - a).cross(c - a).normalized();
    const Eigen::Isometry3d X_PD = PadFrame(p, n);
    for (plants::PadSize pad : kPads) {
      const double r = plants::PadDiameter(pad) / 2.0;
      RejectedPoint rejected{pad, p, n, RejectedPoint::Reason::kNoSeal};
      const plants::SuctionSealResult seal =
          plants::TestSuctionSeal(mesh, Eigen::Isometry3d::Identity(), X_PD, 2.0 * r);
      if (!seal.sealed) {
        out.rejected.push_back(rejected);
        continue;
      }
      const double force = params.module_strength / 255.0 * M_PI * r * r * params.max_pressure_difference;
      // The centre of mass is P's origin; its distance from the pad axis through p.
      const Eigen::Vector3d to_com = -p;
      const double d = (to_com - to_com.dot(n) * n).norm();
      const double load = std::max(weight / force, weight * d / (force * r));
      if (load > params.load_margin) {
        rejected.reason = RejectedPoint::Reason::kOverload;
        out.rejected.push_back(rejected);
        continue;
      }
      bool blocked = RayHitsMesh(mesh, p + params.approach_clearance * n, n);
      for (int j = 0; j < params.approach_rays && !blocked; ++j) {
        const double angle = 2.0 * M_PI * j / params.approach_rays;
        const Eigen::Vector3d rim = X_PD * Eigen::Vector3d(r * std::cos(angle), r * std::sin(angle), 0.0);
        blocked = RayHitsMesh(mesh, rim + params.approach_clearance * n, n);
      }
      if (blocked) {
        rejected.reason = RejectedPoint::Reason::kApproachBlocked;
        out.rejected.push_back(rejected);
        continue;
      }
      accepted.push_back(SuctionPoint{pad, p, n, load});
    }
  }
  // Per pad: best load first, then thin out near-duplicates.
  std::stable_sort(accepted.begin(), accepted.end(), [](const SuctionPoint& x, const SuctionPoint& y) {
    if (x.pad != y.pad) return static_cast<int>(x.pad) < static_cast<int>(y.pad);
    return x.load_ratio < y.load_ratio;
  });
  for (const SuctionPoint& s : accepted) {
    bool near = false;
    for (const SuctionPoint& kept : out.points) {
      if (kept.pad == s.pad && (kept.p_P - s.p_P).norm() < params.min_spacing) {
        near = true;
        break;
      }
    }
    if (!near) out.points.push_back(s);
  }
  return out;
}

std::vector<perception::LabelMeShape> ProjectSuctionLabels(const PartSuctionLabels& labels, std::int32_t part_id,
                                                           const Eigen::Isometry3d& X_WP, const Eigen::Isometry3d& X_WC,
                                                           const perception::CameraIntrinsics& K,
                                                           const perception::DepthImage& depth,
                                                           const perception::LabelImage& ids,
                                                           const ProjectionParams& params) {
  if (depth.width() != K.width() || depth.height() != K.height() || ids.width() != K.width() ||
      ids.height() != K.height()) {
    std::ostringstream os;
    os << "ProjectSuctionLabels: depth " << depth.width() << "x" << depth.height() << " and ids " << ids.width() << "x"
       << ids.height() << " must both be the intrinsics' " << K.width() << "x" << K.height();
    throw std::invalid_argument(os.str());
  }
  const Eigen::Isometry3d X_CP = X_WC.inverse() * X_WP;
  std::vector<perception::LabelMeShape> shapes;
  int kept[3] = {0, 0, 0};
  for (const SuctionPoint& s : labels.points) {
    int& count = kept[static_cast<int>(s.pad)];
    if (count >= params.max_points_per_pad) continue;
    const Eigen::Vector3d p_C = X_CP * s.p_P;          // eq. A.2-A.3 (the label is known in P)
    const Eigen::Vector3d n_C = X_CP.linear() * s.n_P;
    if (n_C.dot(p_C) >= 0.0) continue;                 // the face looks away from the camera
    const perception::PixelProjection proj = K.Project(p_C);  // eq. A.4
    if (!proj.ok()) continue;
    const int u = static_cast<int>(std::lround(proj.uv.x())), v = static_cast<int>(std::lround(proj.uv.y()));
    if (u < 0 || v < 0 || u >= K.width() || v >= K.height()) continue;
    if (ids(u, v) != part_id) continue;
    if (std::abs(depth(u, v) - p_C.z()) > params.depth_tolerance) continue;  // occluded
    perception::LabelMeShape shape;
    shape.label = SuctionLabelKind(s.pad);
    shape.points = {proj.uv};
    shapes.push_back(shape);
    ++count;
  }
  return shapes;
}

}  // namespace tracepick::synthetic
