#pragma once

#include <string>
#include <vector>

#include "tracepick/common/triangle_mesh.h"

/// Generated closed, outward-wound meshes (metres): primitives and the five thesis parts
/// (thesis table 3.1 bounding boxes). Each part is built in a CAD-like frame M centred on its
/// bounding box (z = thickness / axis); the catalogue moves it into its principal frame.
namespace tracepick::parts {

/// Box of full extents `size`, centred at the origin.
TriangleMesh BoxMesh(const Eigen::Vector3d& size);
/// Cylinder along z, centred at the origin, `segments` >= 3 around.
TriangleMesh CylinderMesh(double radius, double length, int segments = 48);
/// UV sphere centred at the origin, `rings` >= 2 latitude bands, `segments` >= 3 around.
TriangleMesh SphereMesh(double radius, int rings = 16, int segments = 32);

/// Spur gear geometry (involute teeth, pressure angle 20 degrees, full-depth: addendum = module,
/// dedendum = 1.25 module), axis z, centred.
struct GearParams {
  double module = 0.0025;    ///< m
  int teeth = 50;
  double width = 0.025;      ///< m, face width (along z)
  double bore_diameter = 0.030;  ///< m
  int flank_samples = 4;     ///< points per involute flank (root to tip)
};
/// Tip diameter = module (teeth + 2). Throws std::invalid_argument for a bore that reaches the
/// root circle, < 6 teeth or non-positive sizes.
TriangleMesh GearMesh(const GearParams& params);

/// Housing 78 x 40 x 30 mm: an aluminium die-cast shell, rounded vertical edges (r 4 mm), 3 mm
/// walls, open at the bottom (cavity 24 mm deep), flat closed top.
TriangleMesh HousingMesh();
/// Gearwheel Ø130 x 25 mm: module 2.5, 50 teeth, Ø30 bore.
TriangleMesh GearwheelMesh();
/// Support gearwheel Ø108 x 4 mm: module 2, 52 teeth, Ø20 bore.
TriangleMesh SupportGearwheelMesh();
/// Baseplate 190 x 140 x 5 mm: a rectangle whose +x edge is a convex arc (20 mm sagitta).
TriangleMesh BaseplateMesh();
/// Motor 28 x 28 x 45 mm along +z: Ø28 x 35 mm body, square flange 28 x 28 x 4 mm, Ø5 x 6 mm
/// shaft; three closed shells stacked face to face (so volume sums exactly).
TriangleMesh MotorMesh();

/// One generated thesis part and the models/parts file that holds it.
struct GeneratedPartMesh {
  std::string name;  ///< catalogue name
  std::string file;  ///< file name in models/parts (written in millimetres: CAD-like, catalogue scale 0.001)
  TriangleMesh mesh_M;  ///< metres
};
/// The five thesis parts in catalogue order: housing (OBJ), gearwheel, support_gearwheel,
/// baseplate (binary STL), motor (OBJ); `generate_part_meshes` writes them.
std::vector<GeneratedPartMesh> ThesisPartMeshes();

}  // namespace tracepick::parts
