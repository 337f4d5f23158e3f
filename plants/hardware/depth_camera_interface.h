#pragma once

#include <optional>

#include <Eigen/Geometry>

#include "tracepick/perception/camera_intrinsics.h"
#include "tracepick/perception/color_image.h"
#include "tracepick/perception/depth_image.h"

namespace tracepick::hardware {

/// One capture of a depth source.
struct DepthCapture {
  perception::DepthImage depth{1, 1};
  perception::CameraIntrinsics intrinsics{1, 1, 1.0, 1.0, 0.0, 0.0};
  /// Camera pose at capture when the source knows it (a recording); otherwise the plant uses
  /// FK of the measured joints to tcp_c.
  std::optional<Eigen::Isometry3d> X_RC;
  std::optional<perception::ColorImage> color;
};

/// A depth camera (a replay of recorded frames, or a live driver). To add a live driver (e.g.
/// librealsense, which Debian does not package): implement Capture, returning the newest frame
/// in metres, and register a `camera.type` for it in cell_config_yaml.cc.
class DepthCameraInterface {
 public:
  virtual ~DepthCameraInterface() = default;
  /// The next frame; throws on a device error.
  virtual DepthCapture Capture() = 0;
  /// The intrinsics of every capture when known before the first (a recording, a configured
  /// device), so a diagram can be built for them; nullopt: unknown.
  virtual std::optional<perception::CameraIntrinsics> intrinsics() const { return std::nullopt; }
};

}  // namespace tracepick::hardware
