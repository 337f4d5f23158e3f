#include "tracepick/systems/tracepen/operator_model.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "tracepick/common/frames.h"
#include "tracepick/systems/tracepen/pen_types.h"

namespace tracepick::tracepen {
namespace {

[[noreturn]] void Bad(const std::string& what) { throw std::invalid_argument("OperatorConfig: " + what); }

void CheckNonNegative(const char* name, double v) {
  if (!(v >= 0.0) || !std::isfinite(v)) Bad(std::string(name) + " must be finite and >= 0, got " + std::to_string(v));
}

double PointSegmentDistance(const Eigen::Vector3d& p, const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  const Eigen::Vector3d ab = b - a;
  const double len2 = ab.squaredNorm();
  const double s = len2 > 0.0 ? std::clamp((p - a).dot(ab) / len2, 0.0, 1.0) : 0.0;
  return (a + s * ab - p).norm();
}

// Moller-Trumbore: does the open segment a-b cross triangle (p0, p1, p2)?
bool SegmentHitsTriangle(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& p0,
                         const Eigen::Vector3d& p1, const Eigen::Vector3d& p2) {
  const Eigen::Vector3d d = b - a, e1 = p1 - p0, e2 = p2 - p0;
  const Eigen::Vector3d h = d.cross(e2);
  const double det = e1.dot(h);
  if (std::abs(det) < 1e-15) return false;
  const Eigen::Vector3d s = a - p0;
  const double u = s.dot(h) / det;
  if (u < 0.0 || u > 1.0) return false;
  const Eigen::Vector3d q = s.cross(e1);
  const double v = d.dot(q) / det;
  if (v < 0.0 || u + v > 1.0) return false;
  const double t = e2.dot(q) / det;
  return t > 1e-9 && t < 1.0 - 1e-9;
}

}  // namespace

std::map<std::string, TriangleMesh> MeshesFromCatalogue(const parts::PartCatalogue& catalogue) {
  std::map<std::string, TriangleMesh> meshes;
  for (const std::string& name : catalogue.names()) meshes[name] = catalogue.Get(name).visual_mesh;
  return meshes;
}

void OperatorConfig::Validate() const {
  if (policy == TargetPolicy::kNamed && named_id <= 0 && named_type.empty()) {
    Bad("policy kNamed needs named_id > 0 or a named_type");
  }
  if (!(max_tilt_rad > 0.0) || !(max_tilt_rad < M_PI / 2)) Bad("max_tilt_rad must be in (0, pi/2), got " + std::to_string(max_tilt_rad));
  CheckNonNegative("edge_margin_m", edge_margin_m);
  CheckNonNegative("min_face_margin_m", min_face_margin_m);
  if (!(central_share > 0.0 && central_share <= 1.0)) Bad("central_share must be in (0, 1], got " + std::to_string(central_share));
  if (candidates < 1) Bad("candidates must be >= 1, got " + std::to_string(candidates));
  CheckNonNegative("placement_sigma_m", placement_sigma_m);
  CheckNonNegative("tracker_sigma_m", tracker_sigma_m);
  CheckNonNegative("tracker_sigma_per_m", tracker_sigma_per_m);
  CheckNonNegative("reaction_time_s", reaction_time_s);
  CheckNonNegative("touch_time_s", touch_time_s);
  if (!sweet_spot_P.allFinite()) Bad("sweet_spot_P is not finite");
  for (size_t i = 0; i < stations_P.size(); ++i) {
    if (!stations_P[i].allFinite()) Bad("stations_P[" + std::to_string(i) + "] is not finite");
  }
  CheckNonNegative("pen_sensor_height_m", pen_sensor_height_m);
  if (!(occluded_sigma_factor >= 1.0) || !std::isfinite(occluded_sigma_factor)) {
    Bad("occluded_sigma_factor must be finite and >= 1, got " + std::to_string(occluded_sigma_factor));
  }
  const Eigen::Matrix3d R = X_RP.linear();
  if (!X_RP.matrix().allFinite() || (R.transpose() * R - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff() > 1e-6 ||
      R.determinant() <= 0.0) {
    Bad("X_RP is not a rigid transform");
  }
}

OperatorModel::OperatorModel(OperatorConfig config, std::map<std::string, TriangleMesh> meshes)
    : config_(std::move(config)) {
  config_.Validate();
  for (auto& [type, mesh] : meshes) {
    mesh.Validate("OperatorModel mesh '" + type + "'");
    if (mesh.empty()) throw std::invalid_argument("OperatorModel: mesh '" + type + "' has no triangles");
    TypeMesh t;
    // Weld vertices on a 1 um grid: part meshes often repeat vertices per face (flat shading),
    // and the boundary of an up-facing region is only found through shared edges.
    std::map<std::array<long long, 3>, int> ids;
    std::vector<int> weld(mesh.vertices.size());
    for (size_t i = 0; i < mesh.vertices.size(); ++i) {
      const Eigen::Vector3d q = mesh.vertices[i] * 1e6;
      const std::array<long long, 3> key = {std::llround(q.x()), std::llround(q.y()), std::llround(q.z())};
      weld[i] = ids.emplace(key, static_cast<int>(ids.size())).first->second;
    }
    for (size_t f = 0; f < mesh.triangles.size(); ++f) {
      const Eigen::Vector3i& tri = mesh.triangles[f];
      const std::array<int, 3> w = {weld[tri[0]], weld[tri[1]], weld[tri[2]]};
      t.welded.push_back(w);
      for (int k = 0; k < 3; ++k) {
        const int a = w[k], b = w[(k + 1) % 3];
        t.edges[{std::min(a, b), std::max(a, b)}].push_back(static_cast<int>(f));
      }
    }
    t.mesh = std::move(mesh);
    types_.emplace(type, std::move(t));
  }
}

double OperatorModel::TrackerSigma(const Eigen::Vector3d& p_P) const {
  return config_.tracker_sigma_m + config_.tracker_sigma_per_m * (p_P - config_.sweet_spot_P).norm();
}

std::vector<const plants::PartPose*> OperatorModel::Choose(const plants::PartPoses& parts, RandomGenerator* rng,
                                                          std::string* reason) const {
  std::vector<const plants::PartPose*> known;
  for (const auto& p : parts) {
    if (types_.count(p.type)) known.push_back(&p);
  }
  if (known.empty()) {
    *reason = parts.empty() ? "no parts in the scene" : "no part in the scene has a mesh (types unknown to the operator)";
    return {};
  }
  const plants::PartPose* chosen = nullptr;
  std::vector<const plants::PartPose*> order;  // topmost: every part that faces up, highest first
  switch (config_.policy) {
    case TargetPolicy::kTopmost: {
      // The highest part that shows a face the pen can touch (a person skips a part standing
      // on its edge and touches the next one down).
      const double cos_tilt = std::cos(config_.max_tilt_rad);
      const auto faces_up = [&](const plants::PartPose* p) {
        const TriangleMesh& mesh = types_.at(p->type).mesh;
        for (const Eigen::Vector3i& t : mesh.triangles) {
          const Eigen::Vector3d n =
              (mesh.vertices[t[1]] - mesh.vertices[t[0]]).cross(mesh.vertices[t[2]] - mesh.vertices[t[0]]);
          if (n.norm() > 0.0 && (p->X_RP.linear() * n).normalized().z() >= cos_tilt) return true;
        }
        return false;
      };
      double best_any = -std::numeric_limits<double>::infinity();
      const plants::PartPose* highest = nullptr;
      std::vector<std::pair<double, const plants::PartPose*>> up;
      for (const auto* p : known) {
        double top = -std::numeric_limits<double>::infinity();
        for (const auto& v : types_.at(p->type).mesh.vertices) top = std::max(top, (p->X_RP * v).z());
        if (top > best_any) {
          best_any = top;
          highest = p;
        }
        if (faces_up(p)) up.emplace_back(top, p);
      }
      // Highest first; equal heights by id, so the order never depends on the scene's listing.
      std::sort(up.begin(), up.end(), [](const auto& a, const auto& b) {
        return a.first != b.first ? a.first > b.first : a.second->id < b.second->id;
      });
      for (const auto& entry : up) order.push_back(entry.second);
      if (order.empty()) order.push_back(highest);  // none faces up: Touch says so for the highest
      return order;
    }
    case TargetPolicy::kRandomFree: {
      // Parts with a face up, in random order (Fisher-Yates on the seeded generator).
      const double cos_tilt = std::cos(config_.max_tilt_rad);
      for (const auto* p : known) {
        const TriangleMesh& mesh = types_.at(p->type).mesh;
        for (const Eigen::Vector3i& t : mesh.triangles) {
          const Eigen::Vector3d n =
              (mesh.vertices[t[1]] - mesh.vertices[t[0]]).cross(mesh.vertices[t[2]] - mesh.vertices[t[0]]);
          if (n.norm() > 0.0 && (p->X_RP.linear() * n).normalized().z() >= cos_tilt) {
            order.push_back(p);
            break;
          }
        }
      }
      for (std::size_t i = order.size(); i > 1; --i) {
        const auto j = std::min(i - 1, static_cast<std::size_t>(rng->Uniform() * static_cast<double>(i)));
        std::swap(order[i - 1], order[j]);
      }
      if (order.empty()) order.push_back(known.front());  // none faces up: Touch says so
      return order;
    }
    case TargetPolicy::kRandom: {
      const auto i = std::min(known.size() - 1, static_cast<size_t>(rng->Uniform() * known.size()));
      chosen = known[i];
      break;
    }
    case TargetPolicy::kNamed:
      for (const auto* p : known) {
        const bool match = config_.named_id > 0 ? p->id == config_.named_id : p->type == config_.named_type;
        if (match && (!chosen || p->id < chosen->id)) chosen = p;
      }
      if (!chosen) {
        *reason = config_.named_id > 0 ? "the named part id " + std::to_string(config_.named_id) + " is not in the scene"
                                       : "no part of the named type '" + config_.named_type + "' in the scene";
        return {};
      }
      break;
  }
  return {chosen};
}

TouchSample OperatorModel::Touch(const plants::PartPoses& parts, RandomGenerator* rng) const {
  TouchSample out;
  const std::vector<const plants::PartPose*> choices = Choose(parts, rng, &out.reason);
  if (choices.empty()) return out;
  // A person passes over a part with no spot to touch (a plate standing on its edge, a face that
  // is covered) and touches the next one down; the last choice is aimed at regardless.
  for (std::size_t i = 0; i < choices.size(); ++i) {
    out = TouchSample{};
    if (AimAt(*choices[i], parts, rng, /*need_good_spot=*/i + 1 < choices.size(), &out)) break;
    if (i + 1 == choices.size()) return out;
  }
  return AddErrors(parts, rng, out);
}

bool OperatorModel::AimAt(const plants::PartPose& target, const plants::PartPoses& parts, RandomGenerator* rng,
                          bool need_good_spot, TouchSample* result) const {
  TouchSample& out = *result;
  const plants::PartPose* part = &target;
  const TypeMesh* type = &types_.at(part->type);
  out.part_id = part->id;
  const TriangleMesh& mesh = type->mesh;
  const Eigen::Isometry3d& X_RO = part->X_RP;  // part frame O in R (the plant names it X_RP)
  const double cos_tilt = std::cos(config_.max_tilt_rad);
  // Up-facing triangles in R, and their areas for area-uniform sampling.
  std::vector<char> up(mesh.triangles.size(), 0);
  std::vector<double> cumulative;
  std::vector<int> faces;
  double total = 0.0;
  for (size_t f = 0; f < mesh.triangles.size(); ++f) {
    const Eigen::Vector3i& t = mesh.triangles[f];
    const Eigen::Vector3d n = (mesh.vertices[t[1]] - mesh.vertices[t[0]]).cross(mesh.vertices[t[2]] - mesh.vertices[t[0]]);
    const double area = 0.5 * n.norm();
    if (area <= 0.0) continue;
    if ((X_RO.linear() * n).normalized().z() >= cos_tilt) {
      up[f] = 1;
      total += area;
      cumulative.push_back(total);
      faces.push_back(static_cast<int>(f));
    }
  }
  if (faces.empty()) {
    out.reason = "part " + std::to_string(part->id) + " ('" + part->type + "') has no surface facing up within " +
                 std::to_string(config_.max_tilt_rad) + " rad";
    return false;
  }
  // Boundary of the up-facing region: edges with not exactly two up-facing triangles.
  std::vector<std::pair<Eigen::Vector3d, Eigen::Vector3d>> boundary;
  for (const auto& [edge, tris] : type->edges) {
    int count = 0;
    for (int f : tris) count += up[f];
    if (count == 0 || count == 2) continue;
    // Find the original vertices of that welded edge through one of its triangles.
    for (int f : tris) {
      if (!up[f]) continue;
      const auto& w = type->welded[f];
      const Eigen::Vector3i& t = mesh.triangles[f];
      Eigen::Vector3d a = Eigen::Vector3d::Zero(), b = Eigen::Vector3d::Zero();
      for (int k = 0; k < 3; ++k) {
        if (w[k] == edge.first) a = mesh.vertices[t[k]];
        if (w[k] == edge.second) b = mesh.vertices[t[k]];
      }
      boundary.emplace_back(X_RO * a, X_RO * b);
      break;
    }
  }
  // Candidates: area-uniform points; aim at a random one far enough from the boundary, or the
  // most central one.
  std::vector<std::pair<Eigen::Vector3d, int>> good;
  struct Sampled {
    Eigen::Vector3d p;
    int face;
    double distance;  // from the up-facing region's boundary
  };
  std::vector<Sampled> sampled;
  Eigen::Vector3d best_point = Eigen::Vector3d::Zero();
  int best_face = faces[0];
  double best_distance = -1.0;
  for (int c = 0; c < config_.candidates; ++c) {
    const double r = rng->Uniform() * total;
    const size_t k = std::min(faces.size() - 1, static_cast<size_t>(std::upper_bound(cumulative.begin(), cumulative.end(), r) -
                                                                     cumulative.begin()));
    const Eigen::Vector3i& t = mesh.triangles[faces[k]];
    double u = rng->Uniform(), v = rng->Uniform();
    if (u + v > 1.0) {
      u = 1.0 - u;
      v = 1.0 - v;
    }
    const Eigen::Vector3d p = X_RO * (mesh.vertices[t[0]] + u * (mesh.vertices[t[1]] - mesh.vertices[t[0]]) +
                                      v * (mesh.vertices[t[2]] - mesh.vertices[t[0]]));
    double d = std::numeric_limits<double>::infinity();
    for (const auto& [a, b] : boundary) d = std::min(d, PointSegmentDistance(p, a, b));
    sampled.push_back({p, faces[k], d});
    if (d > best_distance) {
      best_distance = d;
      best_point = p;
      best_face = faces[k];
    }
  }
  if (need_good_spot && best_distance < config_.min_face_margin_m) {
    out.reason = "part " + std::to_string(part->id) + " ('" + part->type + "') shows no face " +
                 std::to_string(config_.min_face_margin_m) + " m wide to touch";
    return false;
  }
  const double margin = std::min(config_.edge_margin_m, config_.central_share * best_distance);
  for (const Sampled& s : sampled) {
    if (s.distance >= margin) good.emplace_back(s.p, s.face);
  }
  // A person touches what they can see and reach from above: a point with another part (or an
  // overhang of this one) less than 10 cm above it is not a choice.
  // Each part's box in R, to skip the triangle tests of parts nowhere above the point.
  std::vector<Eigen::AlignedBox3d> boxes(parts.size());
  for (std::size_t i = 0; i < parts.size(); ++i) {
    const auto it = types_.find(parts[i].type);
    if (it == types_.end()) continue;
    for (const Eigen::Vector3d& v : it->second.mesh.vertices) boxes[i].extend(parts[i].X_RP * v);
  }
  const auto covered = [&](const Eigen::Vector3d& point, bool by_others_only = false) {
    const Eigen::Vector3d from = point + 0.001 * Eigen::Vector3d::UnitZ();
    const Eigen::Vector3d to = point + 0.1 * Eigen::Vector3d::UnitZ();
    for (std::size_t i = 0; i < parts.size(); ++i) {
      const plants::PartPose& other = parts[i];
      if (by_others_only && other.id == part->id) continue;
      const Eigen::AlignedBox3d& box = boxes[i];
      if (box.isEmpty() || point.x() < box.min().x() || point.x() > box.max().x() || point.y() < box.min().y() ||
          point.y() > box.max().y() || box.max().z() < from.z() || box.min().z() > to.z()) {
        continue;
      }
      const auto it = types_.find(other.type);
      if (it == types_.end()) continue;
      const TriangleMesh& m = it->second.mesh;
      for (const Eigen::Vector3i& tri : m.triangles) {
        if (SegmentHitsTriangle(from, to, other.X_RP * m.vertices[tri[0]], other.X_RP * m.vertices[tri[1]],
                                other.X_RP * m.vertices[tri[2]])) {
          return true;
        }
      }
    }
    return false;
  };
  // Nor a part another one lies on (it would not come out): any up-facing sample with another
  // part above it. Checked only while there are other parts to choose.
  if (need_good_spot) {
    for (const Sampled& s : sampled) {
      if (covered(s.p, /*by_others_only=*/true)) {
        out.reason = "part " + std::to_string(part->id) + " ('" + part->type + "') lies under another part";
        return false;
      }
    }
  }
  while (!good.empty()) {
    const auto i = std::min(good.size() - 1, static_cast<size_t>(rng->Uniform() * good.size()));
    if (!covered(good[i].first)) {
      best_point = good[i].first;
      best_face = good[i].second;
      break;
    }
    good.erase(good.begin() + static_cast<std::ptrdiff_t>(i));
  }
  if (good.empty() && need_good_spot) {
    out.reason = "part " + std::to_string(part->id) + " ('" + part->type + "') has no uncovered point well inside a face";
    return false;
  }
  if (good.empty() && covered(best_point)) {
    out.reason = "part " + std::to_string(part->id) + " ('" + part->type + "') has no up-facing point that is not covered";
    return false;
  }
  const Eigen::Vector3i& t = mesh.triangles[best_face];
  const Eigen::Vector3d n_R =
      (X_RO.linear() * (mesh.vertices[t[1]] - mesh.vertices[t[0]]).cross(mesh.vertices[t[2]] - mesh.vertices[t[0]]))
          .normalized();
  // Human placement error in the tangent plane.
  const Eigen::Matrix3d tangents = RotationWithZAxis(n_R);
  const Eigen::Vector3d t1 = tangents.col(0), t2 = tangents.col(1);
  const double g1 = rng->Gaussian(), g2 = rng->Gaussian();
  out.p_R_intended = best_point;
  out.p_R_touched = best_point + config_.placement_sigma_m * (g1 * t1 + g2 * t2);
  out.n_R = n_R;
  return true;
}

TouchSample OperatorModel::AddErrors(const plants::PartPoses& parts, RandomGenerator* rng, TouchSample out) const {
  const Eigen::Vector3d n_R = out.n_R;
  // Occlusion of the stations by the parts (the pen's sensors are above the tip).
  if (!config_.stations_P.empty()) {
    const Eigen::Vector3d sensors_R = out.p_R_touched + config_.pen_sensor_height_m * n_R;
    for (const Eigen::Vector3d& station_P : config_.stations_P) {
      const Eigen::Vector3d station_R = config_.X_RP * station_P;
      bool blocked = false;
      for (const auto& p : parts) {
        const auto it = types_.find(p.type);
        if (it == types_.end()) continue;
        const TriangleMesh& m = it->second.mesh;
        for (size_t f = 0; f < m.triangles.size() && !blocked; ++f) {
          const Eigen::Vector3i& tri = m.triangles[f];
          blocked = SegmentHitsTriangle(sensors_R, station_R, p.X_RP * m.vertices[tri[0]], p.X_RP * m.vertices[tri[1]],
                                        p.X_RP * m.vertices[tri[2]]);
        }
        if (blocked) break;
      }
      out.occluded_stations += blocked ? 1 : 0;
    }
    if (out.occluded_stations == static_cast<int>(config_.stations_P.size())) {
      out.reason = "the pen is occluded from all " + std::to_string(out.occluded_stations) + " lighthouse stations";
      return out;
    }
  }
  // Lighthouse error in P, growing away from the sweet spot.
  const Eigen::Isometry3d X_PR = config_.X_RP.inverse();
  Eigen::Isometry3d X_PT = X_PR * PenTipPoseOnSurface(out.p_R_touched, n_R);
  out.tracker_sigma_m = TrackerSigma(X_PT.translation()) * (out.occluded_stations > 0 ? config_.occluded_sigma_factor : 1.0);
  const Eigen::Vector3d noise(rng->Gaussian(), rng->Gaussian(), rng->Gaussian());
  X_PT.translation() += out.tracker_sigma_m * noise;
  out.X_PT = X_PT;
  out.ok = true;
  return out;
}

}  // namespace tracepick::tracepen
