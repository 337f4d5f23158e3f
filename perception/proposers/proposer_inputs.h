#pragma once

#include <Eigen/Core>

#include "tracepick/perception/camera_intrinsics.h"
#include "tracepick/perception/depth_image.h"

namespace tracepick::perception {

/// The misuse checks every proposer makes on its inputs (grasp_candidates.h): throws
/// std::invalid_argument when the depth image's size is not the intrinsics' or the ROI centre is
/// not finite. Data failures (an ROI outside the image, no depth) are not misuse and pass.
void CheckProposerInputs(const DepthImage& depth, const CameraIntrinsics& intrinsics, const Eigen::Vector2d& roi);

/// The integer pixel nearest to `roi` when it lies on a pixel of the image (the
/// CameraIntrinsics::Contains rule); false otherwise.
bool RoiPixel(const CameraIntrinsics& intrinsics, const Eigen::Vector2d& roi, int* u, int* v);

}  // namespace tracepick::perception
