#include "tracepick/plants/bullet/cell_render_meshes.h"

#include <vector>

#include "tracepick/common/mesh_io.h"
#include "tracepick/plants/parts/part_meshes.h"

namespace tracepick::bullet {

TriangleMesh BinMesh(const BinConfig& b) {
  const Eigen::Vector3d in = b.inner_size;
  const double w = b.wall_thickness;
  TriangleMesh bin;
  auto box = [&](const Eigen::Vector3d& size, const Eigen::Vector3d& centre) {
    bin.Append(parts::BoxMesh(size), Eigen::Isometry3d(Eigen::Translation3d(centre)));
  };
  box({in.x() + 2 * w, in.y() + 2 * w, w}, {0, 0, -w / 2});
  box({w, in.y() + 2 * w, in.z()}, {in.x() / 2 + w / 2, 0, in.z() / 2});
  box({w, in.y() + 2 * w, in.z()}, {-in.x() / 2 - w / 2, 0, in.z() / 2});
  box({in.x(), w, in.z()}, {0, in.y() / 2 + w / 2, in.z() / 2});
  box({in.x(), w, in.z()}, {0, -in.y() / 2 - w / 2, in.z() / 2});
  return bin;
}

rendering::RenderMesh TableRenderMesh(const TableConfig& table) {
  return rendering::RenderMesh{parts::BoxMesh(table.size), kTableRenderLabel, perception::Rgb{120, 100, 80}};
}

rendering::RenderMesh BinRenderMesh(const BinConfig& bin) {
  return rendering::RenderMesh{BinMesh(bin), kBinRenderLabel, perception::Rgb{40, 80, 160}};
}

rendering::RenderMesh LinkRenderMesh(const motion::RobotLink& link) {
  TriangleMesh out;
  const std::vector<motion::Shape>& shapes = link.visuals.empty() ? link.collisions : link.visuals;
  for (const motion::Shape& s : shapes) {
    const motion::Geometry& g = s.geometry;
    switch (g.type) {
      case motion::GeometryType::kBox: out.Append(parts::BoxMesh(g.box_size), s.X_LG); break;
      case motion::GeometryType::kCylinder: out.Append(parts::CylinderMesh(g.radius, g.length, 24), s.X_LG); break;
      case motion::GeometryType::kSphere: out.Append(parts::SphereMesh(g.radius, 8, 16), s.X_LG); break;
      case motion::GeometryType::kMesh:
        out.Append(ReadMesh(g.mesh_path).Transformed(Eigen::Isometry3d::Identity(), g.mesh_scale), s.X_LG);
        break;
    }
  }
  return rendering::RenderMesh{std::move(out), kRobotRenderLabel, perception::Rgb{160, 165, 170}};
}

}  // namespace tracepick::bullet
