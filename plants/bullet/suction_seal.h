#pragma once

#include <cmath>
#include <limits>
#include <string>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "tracepick/common/triangle_mesh.h"

namespace tracepick::plants {

/// Geometric vacuum seal test of a suction pad against a part (pure geometry; the Bullet plant
/// calls it when the pad touches a part, and attaches only when it passes). Modelled on
/// SuctionNet-1Billion's seal score: sample the pad rim, look for the surface along the pad axis
/// from every sample, then require a flat-enough, square-enough contact.
struct SuctionSealParams {
  int rim_samples = 72;              ///< points on the pad rim (SuctionNet-style), >= 3
  double max_rim_gap = 0.002;        ///< m: every rim sample must find the surface within this gap
  double max_axis_angle = 30.0 * M_PI / 180.0;  ///< rad: pad axis vs surface normal (opposite)
  double search_distance = 0.010;    ///< m: how far along the axis (both ways) rays look
};

struct SuctionSealResult {
  bool sealed = false;
  /// "sealed" or why not, e.g. "rim sample 12 of 72 finds no surface within 10 mm of the pad".
  std::string reason;
  double max_gap = std::numeric_limits<double>::infinity();  ///< m, largest rim gap found
  double axis_angle = M_PI;  ///< rad, between -pad axis and the fitted surface normal
  /// Centroid of the rim hits and the fitted outward surface normal, in W (zero when no hits).
  Eigen::Vector3d contact_point_W{Eigen::Vector3d::Zero()};
  Eigen::Vector3d surface_normal_W{Eigen::Vector3d::Zero()};
};

/// Pad frame D: origin at the centre of the pad lip, +z = pad axis pointing out of the pad towards
/// the part. `part_mesh_P` is the part's closed mesh in its frame P, posed at X_WP.
///
/// Every rim sample (circle of diameter `pad_diameter` in D's xy plane) casts a ray along +z_D from
/// search_distance behind the lip; its first hit in front of that start is the surface under that
/// rim point. Sealed when: every sample hits within search_distance of the lip, a plane fitted to
/// the hits is within max_rim_gap of every hit (the rim lies on the surface, no leak), and the
/// fitted plane's outward normal is within max_axis_angle of -z_D. Throws std::invalid_argument for
/// a non-positive / non-finite diameter, rim_samples < 3, or non-positive gap/distance/angle.
///
/// Cost: one bounding-box pass over the mesh, then exact ray tests only against triangles whose
/// projection holds a rim point: ~0.15 ms for the 4800-triangle gearwheel and pad L on this
/// (shared, loaded) machine. Run it when the pad touches a part, not every physics step.
SuctionSealResult TestSuctionSeal(const TriangleMesh& part_mesh_P, const Eigen::Isometry3d& X_WP,
                                  const Eigen::Isometry3d& X_WD, double pad_diameter,
                                  const SuctionSealParams& params = {});

}  // namespace tracepick::plants
