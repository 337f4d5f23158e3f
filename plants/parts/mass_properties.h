#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "tracepick/common/triangle_mesh.h"

namespace tracepick::parts {

/// Mass properties of a uniform-density solid bounded by a closed, outward-wound mesh, computed
/// exactly (for the polyhedron) with the divergence theorem: the mesh is split into tetrahedra
/// (origin, a, b, c) whose signed volume and second moments add up.
struct MassProperties {
  double volume{0.0};                                       ///< m^3
  double mass{0.0};                                         ///< kg
  Eigen::Vector3d com_M{Eigen::Vector3d::Zero()};           ///< centre of mass in the mesh frame M
  Eigen::Matrix3d inertia_com_M{Eigen::Matrix3d::Zero()};  ///< kg m^2 about the COM, M's axes
};

/// Throws std::invalid_argument naming `what` for a non-finite / non-positive density, an open
/// mesh (its face area vectors do not sum to zero: a hole) or a volume that is not positive
/// (inward wound).
MassProperties ComputeMassProperties(const TriangleMesh& mesh_M, double density, const std::string& what = "mesh");

/// Principal frame P of `props`: origin at the COM, axes = eigenvectors of the inertia (a proper
/// rotation). When the inertia is already diagonal in M (relative off-diagonal < 1e-9, e.g. any
/// symmetric generated part), P keeps M's axes, so degenerate moments (cylinders) cannot spin the
/// frame arbitrarily. Otherwise the eigenvectors are ordered and signed to be closest to M's axes.
struct PrincipalAxes {
  Eigen::Isometry3d X_MP{Eigen::Isometry3d::Identity()};
  Eigen::Vector3d moments{Eigen::Vector3d::Zero()};  ///< kg m^2 about P's axes
};
PrincipalAxes ComputePrincipalAxes(const MassProperties& props);

}  // namespace tracepick::parts
