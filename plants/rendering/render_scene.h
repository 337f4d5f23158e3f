#pragma once

#include <cstdint>
#include <vector>

#include "tracepick/common/triangle_mesh.h"
#include "tracepick/perception/color_image.h"

namespace tracepick::rendering {

/// One renderable body: a closed triangle mesh in its own geometry frame G (wound outward, as
/// TriangleMesh documents: back faces are culled), the id written into the label image where this
/// mesh is the nearest surface, and its flat colour.
struct RenderMesh {
  TriangleMesh mesh;
  /// Part id >= 1 for parts (the id of plants::PartPose), < 0 for robot / gripper / cell
  /// geometry. 0 (perception::LabelImage::kNone) is the background and is refused.
  std::int32_t label = 0;
  perception::Rgb color{200, 200, 200};
};

/// The fixed set of meshes a DepthRenderer draws; their poses are given per Render call, in the
/// order they were added.
class RenderScene {
 public:
  /// Adds `m` and returns its index (0, 1, ...), the index of its pose in DepthRenderer::Render.
  /// Throws std::invalid_argument naming the index and label for an invalid mesh
  /// (TriangleMesh::Validate) or label 0.
  int Add(RenderMesh m);
  int size() const { return static_cast<int>(meshes_.size()); }
  /// Throws std::out_of_range naming i and size() outside [0, size()).
  const RenderMesh& mesh(int i) const;
  /// Total triangles of all meshes.
  int triangle_count() const;

 private:
  std::vector<RenderMesh> meshes_;
};

}  // namespace tracepick::rendering
