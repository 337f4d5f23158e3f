#pragma once

#include <memory>
#include <stdexcept>
#include <string>

#include "tracepick/perception/color_image.h"
#include "tracepick/systems/framework/leaf_system.h"

namespace tracepick::hardware {

class CameraError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// A GenICam camera through Aravis: GigE Vision and USB3 Vision 2D cameras (Basler and others).
/// Frames are grabbed one at a time (single-frame acquisition) and converted to RGB; Mono8,
/// RGB8 and BGR8 pixel formats are supported, others throw naming the format.
class AravisCamera {
 public:
  /// `device`: an Aravis device id ("Basler-21234567"), an IP address, or empty for the first
  /// camera found. Throws CameraError naming the device when it cannot be opened.
  explicit AravisCamera(const std::string& device, double timeout_s = 2.0);
  ~AravisCamera();
  AravisCamera(const AravisCamera&) = delete;
  AravisCamera& operator=(const AravisCamera&) = delete;

  const std::string& device() const { return device_; }
  std::string model_name() const;
  /// One frame; throws CameraError on timeout or a failed buffer.
  perception::ColorImage Grab();

 private:
  std::string device_;
  double timeout_s_;
  void* camera_ = nullptr;  // ArvCamera (kept out of the header)
};

/// The camera as a framework block: output `image` (perception::ColorImage), grabbed in a
/// periodic unrestricted update every `period`; a failed grab fails the update with the
/// camera's message (the Simulator then stops, naming it).
class GenICamCameraBlock final : public systems::LeafSystem {
 public:
  GenICamCameraBlock(std::shared_ptr<AravisCamera> camera, double period);

 private:
  systems::EventStatus Grab(const systems::Context& context, systems::State* state) const;
  std::shared_ptr<AravisCamera> camera_;
  int image_ = -1;
};

}  // namespace tracepick::hardware
