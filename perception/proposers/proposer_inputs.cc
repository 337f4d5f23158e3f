#include "tracepick/perception/proposers/proposer_inputs.h"

#include <cmath>
#include <sstream>
#include <stdexcept>

namespace tracepick::perception {

void CheckProposerInputs(const DepthImage& depth, const CameraIntrinsics& intrinsics, const Eigen::Vector2d& roi) {
  if (depth.width() != intrinsics.width() || depth.height() != intrinsics.height()) {
    std::ostringstream os;
    os << "the depth image is " << depth.width() << " x " << depth.height() << " px but the intrinsics are for "
       << intrinsics.width() << " x " << intrinsics.height();
    throw std::invalid_argument(os.str());
  }
  if (!roi.allFinite()) {
    std::ostringstream os;
    os << "roi_center (" << roi.x() << ", " << roi.y() << ") is not finite";
    throw std::invalid_argument(os.str());
  }
}

bool RoiPixel(const CameraIntrinsics& intrinsics, const Eigen::Vector2d& roi, int* u, int* v) {
  if (!intrinsics.Contains(roi.x(), roi.y())) return false;
  // Pixel i covers [i - 0.5, i + 0.5): floor(x + 0.5) stays inside for x just below width - 0.5.
  *u = static_cast<int>(std::floor(roi.x() + 0.5));
  *v = static_cast<int>(std::floor(roi.y() + 0.5));
  return true;
}

}  // namespace tracepick::perception
