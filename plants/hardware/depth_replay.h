#pragma once

#include <optional>
#include <string>
#include <vector>

#include "tracepick/plants/hardware/depth_camera_interface.h"

namespace tracepick::hardware {

/// Replays recorded depth frames: an index YAML file
///
///   intrinsics: {width: 640, height: 480, fx: 615.0, fy: 615.0, cx: 319.5, cy: 239.5}
///   loop: true                    # after the last frame start again (false: repeat the last)
///   frames:
///     - depth: frame_0000.png     # 16-bit PNG in mm (relative to the index file), or .npy (m)
///       X_RC: [x, y, z, qw, qx, qy, qz]   # camera pose in R at capture (m, unit quaternion);
///                                          # optional: without it the plant uses FK (as live)
///
/// Files are read lazily, one per Capture; errors name the index file, the frame and the field.
class DepthReplaySource final : public DepthCameraInterface {
 public:
  explicit DepthReplaySource(const std::string& index_path);
  DepthCapture Capture() override;
  std::optional<perception::CameraIntrinsics> intrinsics() const override { return intrinsics_; }
  int num_frames() const { return static_cast<int>(frames_.size()); }

 private:
  struct Frame {
    std::string depth_path;
    std::optional<Eigen::Isometry3d> X_RC;
  };
  std::string index_path_;
  perception::CameraIntrinsics intrinsics_{1, 1, 1.0, 1.0, 0.0, 0.0};
  bool loop_ = true;
  std::vector<Frame> frames_;
  int next_ = 0;
};

}  // namespace tracepick::hardware
