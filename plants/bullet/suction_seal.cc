#include "tracepick/plants/bullet/suction_seal.h"

#include <algorithm>
#include <cstdio>
#include <stdexcept>
#include <vector>

#include <Eigen/Eigenvalues>

namespace tracepick::plants {
namespace {

std::string Mm(double metres) {
  char buffer[32];
  std::snprintf(buffer, sizeof(buffer), "%.2f mm", 1000.0 * metres);
  return buffer;
}

std::string Deg(double radians) {
  char buffer[32];
  std::snprintf(buffer, sizeof(buffer), "%.1f deg", radians * 180.0 / M_PI);
  return buffer;
}

// A triangle that survived the bounding-box early-out, with its precomputed edges.
struct Candidate {
  Eigen::Vector3d a, e1, e2, normal;  // normal = e1 x e2 (outward for an outward-wound mesh)
};

// Moller-Trumbore; edges inclusive so a ray through a shared edge hits one of its triangles.
bool Intersect(const Candidate& tri, const Eigen::Vector3d& origin, const Eigen::Vector3d& dir, double* t) {
  const Eigen::Vector3d p = dir.cross(tri.e2);
  const double det = tri.e1.dot(p);
  if (std::abs(det) < 1e-300) return false;
  const double inv = 1.0 / det;
  const Eigen::Vector3d s = origin - tri.a;
  const double u = s.dot(p) * inv;
  const double eps = 1e-10;
  if (u < -eps || u > 1.0 + eps) return false;
  const Eigen::Vector3d q = s.cross(tri.e1);
  const double v = dir.dot(q) * inv;
  if (v < -eps || u + v > 1.0 + eps) return false;
  *t = tri.e2.dot(q) * inv;
  return true;
}

}  // namespace

SuctionSealResult TestSuctionSeal(const TriangleMesh& part_mesh_P, const Eigen::Isometry3d& X_WP,
                                  const Eigen::Isometry3d& X_WD, double pad_diameter,
                                  const SuctionSealParams& params) {
  if (!(std::isfinite(pad_diameter) && pad_diameter > 0.0)) {
    throw std::invalid_argument("TestSuctionSeal: pad_diameter must be finite and > 0, got " +
                                std::to_string(pad_diameter));
  }
  if (params.rim_samples < 3) {
    throw std::invalid_argument("TestSuctionSeal: rim_samples must be >= 3, got " + std::to_string(params.rim_samples));
  }
  if (!(params.max_rim_gap > 0.0) || !(params.search_distance > 0.0) || !(params.max_axis_angle > 0.0)) {
    throw std::invalid_argument("TestSuctionSeal: max_rim_gap, search_distance and max_axis_angle must be > 0");
  }
  if (!X_WP.matrix().allFinite() || !X_WD.matrix().allFinite()) {
    throw std::invalid_argument("TestSuctionSeal: X_WP or X_WD is not finite");
  }
  part_mesh_P.Validate("TestSuctionSeal part mesh");

  // Work in P: the mesh stays put, only the pad moves, and the answer cannot depend on X_WP.
  const Eigen::Isometry3d X_PD = X_WP.inverse() * X_WD;
  const Eigen::Vector3d o = X_PD.translation();
  const Eigen::Vector3d x = X_PD.linear().col(0), y = X_PD.linear().col(1), z = X_PD.linear().col(2);
  const double radius = 0.5 * pad_diameter, reach = params.search_distance;
  const int n = params.rim_samples;

  // Every ray starts `reach` behind the lip and runs 2 reach along +z: the rim may meet the surface
  // in front of the lip (pad not yet pressed on) or behind it (pad pressed in / bellows compressed).
  std::vector<Eigen::Vector3d> start(n);
  Eigen::AlignedBox3d sweep;
  for (int i = 0; i < n; ++i) {
    const double a = 2.0 * M_PI * i / n;
    const Eigen::Vector3d rim = o + radius * (std::cos(a) * x + std::sin(a) * y);
    start[i] = rim - reach * z;
    sweep.extend(start[i]);
    sweep.extend(rim + reach * z);
  }
  const Eigen::Vector3d pad(1e-9, 1e-9, 1e-9);
  sweep.extend(sweep.min() - pad);
  sweep.extend(sweep.max() + pad);

  // Bounding-box early-out: only triangles touching the swept rim tube (a few dozen of thousands).
  std::vector<Candidate> candidates;
  for (const auto& t : part_mesh_P.triangles) {
    const Eigen::Vector3d& a = part_mesh_P.vertices[t[0]];
    const Eigen::Vector3d& b = part_mesh_P.vertices[t[1]];
    const Eigen::Vector3d& c = part_mesh_P.vertices[t[2]];
    const Eigen::Vector3d lo = a.cwiseMin(b).cwiseMin(c), hi = a.cwiseMax(b).cwiseMax(c);
    if ((hi.array() < sweep.min().array()).any() || (lo.array() > sweep.max().array()).any()) continue;
    Candidate cand{a, b - a, c - a, (b - a).cross(c - a)};
    if (cand.normal.dot(z) >= 0.0) continue;  // only surfaces facing the pad can seal against it
    candidates.push_back(cand);
  }

  std::vector<double> best(n, std::numeric_limits<double>::infinity());
  auto test = [&](const Candidate& c, int i) {
    double t = 0.0;
    if (Intersect(c, start[i], z, &t) && t >= 0.0 && t <= 2.0 * reach && t < best[i]) best[i] = t;
  };
  // Rim points in D's xy coordinates: a ray can only hit a triangle whose xy projection holds its
  // point, a cheap 2D test before the exact ray-triangle test.
  std::vector<double> ru(n), rv(n);
  for (int i = 0; i < n; ++i) {
    const Eigen::Vector3d rel = start[i] - o;
    ru[i] = rel.dot(x);
    rv[i] = rel.dot(y);
  }
  for (const Candidate& c : candidates) {
    const Eigen::Vector3d p0 = c.a - o, p1 = p0 + c.e1, p2 = p0 + c.e2;
    const double x0 = p0.dot(x), y0 = p0.dot(y), x1 = p1.dot(x), y1 = p1.dot(y), x2 = p2.dot(x), y2 = p2.dot(y);
    const double inside = radius * radius * (1.0 - 1e-9);
    if (x0 * x0 + y0 * y0 < inside && x1 * x1 + y1 * y1 < inside && x2 * x2 + y2 * y2 < inside) continue;  // no rim point
    const double area = (x1 - x0) * (y2 - y0) - (y1 - y0) * (x2 - x0);
    const double sgn = area >= 0.0 ? 1.0 : -1.0, eps = 1e-12 * std::abs(area) + 1e-18;
    for (int i = 0; i < n; ++i) {
      const double u = ru[i], v = rv[i];
      const double w0 = sgn * ((x1 - x0) * (v - y0) - (y1 - y0) * (u - x0));
      const double w1 = sgn * ((x2 - x1) * (v - y1) - (y2 - y1) * (u - x1));
      const double w2 = sgn * ((x0 - x2) * (v - y2) - (y0 - y2) * (u - x2));
      if (w0 < -eps || w1 < -eps || w2 < -eps) continue;
      test(c, i);
    }
  }

  SuctionSealResult result;
  std::vector<Eigen::Vector3d> hits;
  std::vector<int> hit_index;
  int first_miss = -1;
  for (int i = 0; i < n; ++i) {
    if (std::isfinite(best[i])) {
      hits.push_back(start[i] + best[i] * z);
      hit_index.push_back(i);
    } else if (first_miss < 0) {
      first_miss = i;
    }
  }

  // Best-fit plane of the hits (the surface the conforming lip settles on).
  if (hits.size() >= 3) {
    Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
    for (const auto& h : hits) centroid += h;
    centroid /= static_cast<double>(hits.size());
    Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
    for (const auto& h : hits) cov += (h - centroid) * (h - centroid).transpose();
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> solver(cov);
    Eigen::Vector3d normal = solver.eigenvectors().col(0);  // smallest spread
    if (normal.dot(z) > 0.0) normal = -normal;               // towards the pad
    result.axis_angle = std::acos(std::clamp(normal.dot(-z), -1.0, 1.0));
    result.contact_point_W = X_WP * centroid;
    result.surface_normal_W = X_WP.linear() * normal;
    if (first_miss < 0) {
      int worst = 0;
      double max_gap = 0.0;
      for (size_t k = 0; k < hits.size(); ++k) {
        const double gap = std::abs((hits[k] - centroid).dot(normal));
        if (gap > max_gap) {
          max_gap = gap;
          worst = hit_index[k];
        }
      }
      result.max_gap = max_gap;
      const std::string of = " of " + std::to_string(n);
      if (max_gap > params.max_rim_gap) {
        result.reason = "rim sample " + std::to_string(worst + 1) + of + " is " + Mm(max_gap) +
                        " off the best-fit surface plane (max_rim_gap " + Mm(params.max_rim_gap) + "): the rim leaks";
        return result;
      }
      if (result.axis_angle > params.max_axis_angle) {
        result.reason = "pad axis is " + Deg(result.axis_angle) + " from the surface normal (max_axis_angle " +
                        Deg(params.max_axis_angle) + ")";
        return result;
      }
      result.sealed = true;
      result.reason = "sealed";
      return result;
    }
  }
  result.reason = "rim sample " + std::to_string(first_miss + 1) + " of " + std::to_string(n) +
                  " finds no surface within " + Mm(reach) + " of the pad lip along the pad axis (" +
                  std::to_string(n - static_cast<int>(hits.size())) + " samples miss: rim off the part or over a gap)";
  return result;
}

}  // namespace tracepick::plants
