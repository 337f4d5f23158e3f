#include "tracepick/plants/parts/part_meshes.h"

#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

namespace tracepick::parts {
namespace {

using Outline = std::vector<Eigen::Vector2d>;  // counter-clockwise seen from +z

int AddRing(TriangleMesh* mesh, const Outline& outline, double z) {
  const int first = static_cast<int>(mesh->vertices.size());
  for (const auto& p : outline) mesh->vertices.emplace_back(p.x(), p.y(), z);
  return first;
}

// Fan cap over an outline that is star-shaped about `centre`; `up` = normal +z.
void AddCap(TriangleMesh* mesh, int ring, int n, const Eigen::Vector2d& centre, double z, bool up) {
  const int c = static_cast<int>(mesh->vertices.size());
  mesh->vertices.emplace_back(centre.x(), centre.y(), z);
  for (int i = 0; i < n; ++i) {
    const int a = ring + i, b = ring + (i + 1) % n;
    if (up) mesh->triangles.emplace_back(c, a, b);
    else mesh->triangles.emplace_back(c, b, a);
  }
}

// Side wall between two copies of an outline (bottom ring below top ring); `outward` = normals
// point away from the outline's inside (an outer wall), else towards it (a bore / pocket wall).
void AddWall(TriangleMesh* mesh, int bottom, int top, int n, bool outward) {
  for (int i = 0; i < n; ++i) {
    const int j = (i + 1) % n;
    if (outward) {
      mesh->triangles.emplace_back(bottom + i, bottom + j, top + j);
      mesh->triangles.emplace_back(bottom + i, top + j, top + i);
    } else {
      mesh->triangles.emplace_back(bottom + i, top + j, bottom + j);
      mesh->triangles.emplace_back(bottom + i, top + i, top + j);
    }
  }
}

// Flat annulus between an outer and an inner ring with matching points (same count, same order).
void AddAnnulus(TriangleMesh* mesh, int outer, int inner, int n, bool up) {
  for (int i = 0; i < n; ++i) {
    const int j = (i + 1) % n;
    if (up) {
      mesh->triangles.emplace_back(inner + i, outer + i, outer + j);
      mesh->triangles.emplace_back(inner + i, outer + j, inner + j);
    } else {
      mesh->triangles.emplace_back(inner + i, outer + j, outer + i);
      mesh->triangles.emplace_back(inner + i, inner + j, outer + j);
    }
  }
}

// Solid prism of a star-shaped outline between z0 < z1.
TriangleMesh ExtrudeStar(const Outline& outline, double z0, double z1) {
  TriangleMesh mesh;
  const int n = static_cast<int>(outline.size());
  const int bottom = AddRing(&mesh, outline, z0);
  const int top = AddRing(&mesh, outline, z1);
  AddWall(&mesh, bottom, top, n, true);
  AddCap(&mesh, top, n, Eigen::Vector2d::Zero(), z1, true);
  AddCap(&mesh, bottom, n, Eigen::Vector2d::Zero(), z0, false);
  return mesh;
}

// Prism of the region between an outer and an inner outline with matching points (a ring with a
// through hole), between z0 < z1.
TriangleMesh ExtrudeRing(const Outline& outer, const Outline& inner, double z0, double z1) {
  TriangleMesh mesh;
  const int n = static_cast<int>(outer.size());
  const int ob = AddRing(&mesh, outer, z0), ot = AddRing(&mesh, outer, z1);
  const int ib = AddRing(&mesh, inner, z0), it = AddRing(&mesh, inner, z1);
  AddWall(&mesh, ob, ot, n, true);
  AddWall(&mesh, ib, it, n, false);
  AddAnnulus(&mesh, ot, it, n, true);
  AddAnnulus(&mesh, ob, ib, n, false);
  return mesh;
}

Outline Circle(double radius, int segments) {
  Outline out;
  for (int i = 0; i < segments; ++i) {
    const double a = 2.0 * M_PI * i / segments;
    out.emplace_back(radius * std::cos(a), radius * std::sin(a));
  }
  return out;
}

// Rounded rectangle (half extents a, b; corner radius r) and its outward unit normals, with
// `per_corner` segments per corner arc, starting at the +x side.
void RoundedRectangle(double a, double b, double r, int per_corner, Outline* points, Outline* normals) {
  const Eigen::Vector2d centres[4] = {{a - r, b - r}, {-(a - r), b - r}, {-(a - r), -(b - r)}, {a - r, -(b - r)}};
  for (int c = 0; c < 4; ++c) {
    for (int k = 0; k <= per_corner; ++k) {
      const double angle = M_PI / 2.0 * (c + static_cast<double>(k) / per_corner);
      const Eigen::Vector2d n(std::cos(angle), std::sin(angle));
      points->push_back(centres[c] + r * n);
      normals->push_back(n);
    }
  }
}

void Require(bool ok, const std::string& what) {
  if (!ok) throw std::invalid_argument(what);
}

}  // namespace

TriangleMesh BoxMesh(const Eigen::Vector3d& size) {
  Require(size.allFinite() && (size.array() > 0.0).all(), "BoxMesh: every extent must be finite and > 0");
  const Eigen::Vector2d h = 0.5 * size.head<2>();
  return ExtrudeStar({{h.x(), -h.y()}, {h.x(), h.y()}, {-h.x(), h.y()}, {-h.x(), -h.y()}}, -0.5 * size.z(),
                     0.5 * size.z());
}

TriangleMesh CylinderMesh(double radius, double length, int segments) {
  Require(radius > 0.0 && length > 0.0 && std::isfinite(radius) && std::isfinite(length),
          "CylinderMesh: radius and length must be finite and > 0");
  Require(segments >= 3, "CylinderMesh: segments must be >= 3, got " + std::to_string(segments));
  return ExtrudeStar(Circle(radius, segments), -0.5 * length, 0.5 * length);
}

TriangleMesh SphereMesh(double radius, int rings, int segments) {
  Require(radius > 0.0 && std::isfinite(radius), "SphereMesh: radius must be finite and > 0");
  Require(rings >= 2 && segments >= 3, "SphereMesh: needs rings >= 2 and segments >= 3");
  TriangleMesh mesh;
  mesh.vertices.emplace_back(0, 0, -radius);  // south pole
  for (int r = 1; r < rings; ++r) {
    const double polar = M_PI * r / rings;  // from the south pole
    for (int s = 0; s < segments; ++s) {
      const double a = 2.0 * M_PI * s / segments;
      mesh.vertices.emplace_back(radius * std::sin(polar) * std::cos(a), radius * std::sin(polar) * std::sin(a),
                                 -radius * std::cos(polar));
    }
  }
  const int north = static_cast<int>(mesh.vertices.size());
  mesh.vertices.emplace_back(0, 0, radius);
  auto ring = [&](int r, int s) { return 1 + (r - 1) * segments + (s % segments); };
  for (int s = 0; s < segments; ++s) {
    mesh.triangles.emplace_back(0, ring(1, s + 1), ring(1, s));
    mesh.triangles.emplace_back(north, ring(rings - 1, s), ring(rings - 1, s + 1));
    for (int r = 1; r + 1 < rings; ++r) {
      mesh.triangles.emplace_back(ring(r, s), ring(r, s + 1), ring(r + 1, s + 1));
      mesh.triangles.emplace_back(ring(r, s), ring(r + 1, s + 1), ring(r + 1, s));
    }
  }
  return mesh;
}

TriangleMesh GearMesh(const GearParams& p) {
  Require(p.module > 0.0 && p.width > 0.0 && p.bore_diameter > 0.0, "GearMesh: module, width and bore must be > 0");
  Require(p.teeth >= 6, "GearMesh: needs >= 6 teeth, got " + std::to_string(p.teeth));
  Require(p.flank_samples >= 2, "GearMesh: flank_samples must be >= 2");
  const double pressure_angle = 20.0 * M_PI / 180.0;
  const double rp = 0.5 * p.module * p.teeth;                 // pitch radius
  const double ra = rp + p.module;                            // tip
  const double rf = rp - 1.25 * p.module;                     // root
  const double rb = rp * std::cos(pressure_angle);            // base circle
  Require(0.5 * p.bore_diameter < rf - p.module,
          "GearMesh: bore diameter " + std::to_string(p.bore_diameter) + " m leaves no rim under the root circle");
  auto involute = [](double alpha) { return std::tan(alpha) - alpha; };
  // Half the tooth's angular thickness at radius r: pi/(2z) at the pitch circle, narrowing along
  // the involute. Below the base circle the flank is radial.
  auto half_angle = [&](double r) {
    const double alpha = r > rb ? std::acos(rb / r) : 0.0;
    return M_PI / (2.0 * p.teeth) + involute(pressure_angle) - involute(alpha);
  };
  Require(half_angle(ra) > 0.0, "GearMesh: pointed teeth (too few teeth for full depth)");
  Outline outer;
  std::vector<double> angles;
  auto add = [&](double r, double angle) {
    outer.emplace_back(r * std::cos(angle), r * std::sin(angle));
    angles.push_back(angle);
  };
  const int fs = p.flank_samples;
  const int tip_points = 1, root_points = 3;  // the tip point sits on the tooth axis
  for (int k = 0; k < p.teeth; ++k) {
    const double centre = 2.0 * M_PI * k / p.teeth;
    for (int i = 0; i < fs; ++i) {  // rising flank, root to tip
      const double r = rf + (ra - rf) * i / (fs - 1);
      add(r, centre - half_angle(r));
    }
    for (int i = 1; i <= tip_points; ++i) {  // tip land
      const double t = static_cast<double>(i) / (tip_points + 1);
      add(ra, centre - half_angle(ra) + 2.0 * half_angle(ra) * t);
    }
    for (int i = fs - 1; i >= 0; --i) {  // falling flank, tip to root
      const double r = rf + (ra - rf) * i / (fs - 1);
      add(r, centre + half_angle(r));
    }
    const double gap_start = centre + half_angle(rf), gap_end = centre + 2.0 * M_PI / p.teeth - half_angle(rf);
    for (int i = 1; i <= root_points; ++i) {  // root land
      add(rf, gap_start + (gap_end - gap_start) * i / (root_points + 1));
    }
  }
  Outline bore;  // same angles as the outline, so the faces are quad strips between them
  const double rb_hole = 0.5 * p.bore_diameter;
  for (double a : angles) bore.emplace_back(rb_hole * std::cos(a), rb_hole * std::sin(a));
  return ExtrudeRing(outer, bore, -0.5 * p.width, 0.5 * p.width);
}

TriangleMesh HousingMesh() {
  const double length = 0.078, width = 0.040, height = 0.030;
  const double corner = 0.004, wall = 0.003, top = 0.006;
  Outline outer, normals;
  RoundedRectangle(0.5 * length, 0.5 * width, corner, 6, &outer, &normals);
  Outline inner;
  for (size_t i = 0; i < outer.size(); ++i) inner.push_back(outer[i] - wall * normals[i]);
  const int n = static_cast<int>(outer.size());
  const double z0 = -0.5 * height, z1 = 0.5 * height, zc = z1 - top;  // cavity ceiling
  TriangleMesh mesh;
  const int ob = AddRing(&mesh, outer, z0), ot = AddRing(&mesh, outer, z1);
  const int ib = AddRing(&mesh, inner, z0), ic = AddRing(&mesh, inner, zc);
  AddWall(&mesh, ob, ot, n, true);                                 // outside
  AddCap(&mesh, ot, n, Eigen::Vector2d::Zero(), z1, true);        // flat top
  AddAnnulus(&mesh, ob, ib, n, false);                             // wall rim at the bottom
  AddWall(&mesh, ib, ic, n, false);                                // cavity walls face inwards
  AddCap(&mesh, ic, n, Eigen::Vector2d::Zero(), zc, false);       // cavity ceiling faces down
  return mesh;
}

TriangleMesh GearwheelMesh() {
  GearParams p;
  p.module = 0.0025;
  p.teeth = 50;
  p.width = 0.025;
  p.bore_diameter = 0.030;
  return GearMesh(p);
}

TriangleMesh SupportGearwheelMesh() {
  GearParams p;
  p.module = 0.002;
  p.teeth = 52;
  p.width = 0.004;
  p.bore_diameter = 0.020;
  return GearMesh(p);
}

TriangleMesh BaseplateMesh() {
  const double a = 0.095, b = 0.070, thickness = 0.005, sagitta = 0.020;
  // The +x edge is an arc through (a - sagitta, -b), (a, 0), (a - sagitta, b).
  const double radius = (b * b + sagitta * sagitta) / (2.0 * sagitta);
  const Eigen::Vector2d centre(a - radius, 0.0);
  const double half = std::asin(b / radius);
  const int arc_segments = 24;
  Outline outline;
  for (int i = 0; i <= arc_segments; ++i) {
    const double t = -half + 2.0 * half * i / arc_segments;
    outline.push_back(centre + radius * Eigen::Vector2d(std::cos(t), std::sin(t)));
  }
  outline.emplace_back(-a, b);
  outline.emplace_back(-a, -b);
  return ExtrudeStar(outline, -0.5 * thickness, 0.5 * thickness);
}

TriangleMesh MotorMesh() {
  // Along +z: body, flange (the motor's front, square like NEMA 11 motors), shaft out of the flange.
  const double body = 0.035, flange = 0.004, shaft = 0.006, total = body + flange + shaft;
  const double z0 = -0.5 * total;
  TriangleMesh mesh = CylinderMesh(0.014, body, 48)
                          .Transformed(Eigen::Isometry3d(Eigen::Translation3d(0, 0, z0 + 0.5 * body)));
  mesh.Append(BoxMesh(Eigen::Vector3d(0.028, 0.028, flange)),
              Eigen::Isometry3d(Eigen::Translation3d(0, 0, z0 + body + 0.5 * flange)));
  mesh.Append(CylinderMesh(0.0025, shaft, 24),
              Eigen::Isometry3d(Eigen::Translation3d(0, 0, z0 + body + flange + 0.5 * shaft)));
  return mesh;
}

std::vector<GeneratedPartMesh> ThesisPartMeshes() {
  return {{"housing", "housing.obj", HousingMesh()},
          {"gearwheel", "gearwheel.stl", GearwheelMesh()},
          {"support_gearwheel", "support_gearwheel.stl", SupportGearwheelMesh()},
          {"baseplate", "baseplate.stl", BaseplateMesh()},
          {"motor", "motor.obj", MotorMesh()}};
}

}  // namespace tracepick::parts
