#include "tracepick/plants/parts/part_builder.h"

#include <cmath>
#include <map>
#include <stdexcept>
#include <tuple>

#include "tracepick/plants/parts/mass_properties.h"

namespace tracepick::parts {

std::vector<Eigen::Vector3d> DistinctVertices(const TriangleMesh& mesh) {
  std::map<std::tuple<double, double, double>, bool> seen;
  std::vector<Eigen::Vector3d> out;
  for (const auto& v : mesh.vertices) {
    if (seen.emplace(std::make_tuple(v.x(), v.y(), v.z()), true).second) out.push_back(v);
  }
  return out;
}

PartType BuildPartType(const PartSpec& spec) {
  const std::string what = "part '" + spec.name + "'";
  if (spec.density.has_value() == spec.mass.has_value()) {
    throw std::invalid_argument(what + ": give exactly one of density and mass");
  }
  const double given = spec.density ? *spec.density : *spec.mass;
  if (!(std::isfinite(given) && given > 0.0)) {
    throw std::invalid_argument(what + ": " + (spec.density ? "density" : "mass") + " must be finite and > 0, got " +
                                std::to_string(given));
  }
  // Unit density first; a given mass then fixes the density (uniform material assumed).
  MassProperties props = ComputeMassProperties(spec.mesh_M, 1.0, what + " mesh");
  const double density = spec.density ? *spec.density : *spec.mass / props.volume;
  props.mass *= density;
  props.inertia_com_M *= density;
  const PrincipalAxes axes = ComputePrincipalAxes(props);
  const Eigen::Isometry3d X_PM = axes.X_MP.inverse();

  PartType part;
  part.name = spec.name;
  part.visual_mesh = spec.mesh_M.Transformed(X_PM);
  part.mass = props.mass;
  part.principal_inertia = axes.moments;
  part.friction = spec.friction;
  part.restitution = spec.restitution;
  part.color = spec.color;
  if (spec.collision_M.empty()) {
    CollisionPrimitive hull;
    hull.kind = CollisionPrimitive::Kind::kConvexHull;
    hull.hull_points = DistinctVertices(part.visual_mesh);
    part.collision.push_back(std::move(hull));
  } else {
    for (CollisionPrimitive g : spec.collision_M) {
      g.X_PG = X_PM * g.X_PG;
      part.collision.push_back(std::move(g));
    }
  }
  part.Validate();
  return part;
}

}  // namespace tracepick::parts
