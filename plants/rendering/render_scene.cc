#include "tracepick/plants/rendering/render_scene.h"

#include <stdexcept>
#include <string>

namespace tracepick::rendering {

int RenderScene::Add(RenderMesh m) {
  const std::string what = "RenderScene::Add: mesh " + std::to_string(meshes_.size()) +
                           " (label " + std::to_string(m.label) + ")";
  if (m.label == 0) {
    throw std::invalid_argument(what +
                                ": label 0 is the background (LabelImage::kNone); use a part id >= 1 "
                                "or a negative id for robot/cell geometry");
  }
  m.mesh.Validate(what);
  meshes_.push_back(std::move(m));
  return size() - 1;
}

const RenderMesh& RenderScene::mesh(int i) const {
  if (i < 0 || i >= size()) {
    throw std::out_of_range("RenderScene::mesh: index " + std::to_string(i) + " outside [0, " +
                            std::to_string(size()) + ")");
  }
  return meshes_[static_cast<size_t>(i)];
}

int RenderScene::triangle_count() const {
  size_t n = 0;
  for (const RenderMesh& m : meshes_) n += m.mesh.triangles.size();
  return static_cast<int>(n);
}

}  // namespace tracepick::rendering
