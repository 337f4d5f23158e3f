#pragma once

#include <string>
#include <vector>

#include <Eigen/Core>

#include "tracepick/perception/float_image.h"
#include "tracepick/perception/labels/grasp_rectangle.h"
#include "tracepick/perception/labels/preprocessing.h"

namespace tracepick::perception {

/// Which of the thesis's two networks a sample, model or metric is for.
enum class FcnTask { kSuction, kGrasp };

/// One preprocessed training/evaluation sample, the contract between the dataset side
/// (perception/dataset, perception/labels: LabelMe files -> crops and label maps) and the network
/// side (perception/fcn: tensors, training, evaluation). All images are S x S crops.
struct FcnSample {
  std::string name;  ///< where it came from (file stem + crop), for reports
  std::string part;  ///< part name for per-part tables (thesis table 5.1); may be empty
  /// Where the crop lies in the frame's full image (a baseline that works on the full image maps
  /// its answers into crop pixels with it).
  CropWindow window;

  /// The normalized depth crop in [0, 1] (holes filled), the network input.
  FloatImage input;
  /// Network targets, one image per output channel: suction {quality}; grasp {quality,
  /// sin 2 theta, cos 2 theta, width / max_width}.
  std::vector<FloatImage> targets;

  /// Ground truth for the evaluation criteria, in crop pixels.
  /// Suction: the labelled discs (centre, radius px); success = best pixel inside one of them.
  std::vector<Eigen::Vector3d> suction_discs;  ///< (u, v, radius)
  /// Grasp: the labelled rectangles; success = angle within 30 deg and IoU > 0.25 with one.
  std::vector<GraspRectangle> grasps;
};

}  // namespace tracepick::perception
