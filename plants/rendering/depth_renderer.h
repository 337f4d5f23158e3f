#pragma once

#include <cstdint>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "tracepick/perception/camera_intrinsics.h"
#include "tracepick/perception/color_image.h"
#include "tracepick/perception/depth_image.h"
#include "tracepick/perception/label_image.h"
#include "tracepick/plants/rendering/render_scene.h"

namespace tracepick::rendering {

struct RenderOptions {
  /// Clip distances (m, camera z): surfaces nearer than `near` are clipped away (triangles crossing
  /// the near plane are cut, not dropped), and surfaces at or beyond `far` are not drawn (0, like
  /// empty space). Need 0 < near < far, both finite. The camera's own minimum range is the noise
  /// model's business (DepthNoiseParams::min_range), not near's.
  double near = 0.05;
  double far = 10.0;
  /// Whether to fill the label and colour images (depth is always rendered). When false the
  /// corresponding output image is left untouched.
  bool labels = true;
  bool color = true;
  /// Flat shading: colour = mesh colour x (ambient + (1 - ambient) |cos angle|), the angle between
  /// the face normal and the ray to the camera (a light at the camera). In [0, 1].
  double ambient = 0.25;
  /// Worker threads for one image (1 = the calling thread only; the image rows are split in
  /// bands). Results are identical for any thread count. >= 1.
  int threads = 1;
};

/// What Render writes; images are resized to the intrinsics' size as needed.
struct RenderOutput {
  perception::DepthImage depth{1, 1};    ///< z-depth (m), 0 = nothing within [near, far]
  perception::LabelImage labels{1, 1};   ///< RenderMesh::label of the nearest surface, 0 = none
  perception::ColorImage color{1, 1};    ///< flat-shaded RGB, black where nothing is hit
};

/// A CPU z-buffer rasterizer of a RenderScene into a pinhole camera (perception::CameraIntrinsics,
/// pixel centres at integer (u, v)). Depth is the camera z of the surface at the pixel centre
/// (perspective-correct: interpolated as 1/z linearly in screen space), written as float metres
/// in the RealSense Z16 convention. Back faces are culled, triangles crossing the near plane are
/// clipped against it, and edges follow the top-left fill rule, so two triangles that share an
/// edge cover each pixel centre on it exactly once.
///
/// Each mesh is drawn from outside only: a camera inside a closed mesh sees through it (all its
/// faces are back faces there), so a plant that can put the camera inside geometry must check
/// that itself. Pixel coverage and depth are exact to 1/256 px (vertices snap to that grid).
///
/// Cost: linear in triangles plus pixels covered; ~13k triangles at 640 x 480 take ~2-2.5 ms on
/// one core of the development machine (benchmarks/rendering_benchmarks.cc).
///
/// Immutable after construction: Render is const and touches no member state, so one renderer
/// may serve many threads at once (each with its own RenderOutput).
class DepthRenderer {
 public:
  explicit DepthRenderer(RenderScene scene);

  const RenderScene& scene() const { return scene_; }

  /// Renders the scene with mesh i at pose X_WG[i] (its geometry frame G in world W) seen by the
  /// camera C at X_WC (OpenCV camera frame: z forward, x right, y down) with intrinsics K.
  /// Throws std::invalid_argument when X_WG.size() != scene().size() (naming both), a pose or the
  /// camera pose is not finite or not rigid (naming it), options are invalid (naming the field
  /// and value), out is null, or K has distortion (not supported).
  void Render(const std::vector<Eigen::Isometry3d>& X_WG, const Eigen::Isometry3d& X_WC,
              const perception::CameraIntrinsics& K, const RenderOptions& options,
              RenderOutput* out) const;

 private:
  RenderScene scene_;
  // Prefix sums over the meshes (size() + 1 entries): mesh i owns the global vertices
  // [vertex_offset_[i], vertex_offset_[i + 1]) and triangles [triangle_offset_[i], ...), the
  // numbering of the per-render scratch arrays and of the per-pixel triangle ids.
  std::vector<int> vertex_offset_;
  std::vector<int> triangle_offset_;
  // The mesh index and label of each global triangle (resolving per-pixel triangle ids).
  std::vector<std::int32_t> triangle_mesh_;
  std::vector<std::int32_t> triangle_label_;
};

}  // namespace tracepick::rendering
