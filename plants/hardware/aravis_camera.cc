#include "tracepick/plants/hardware/aravis_camera.h"

#include <arv.h>

#include <algorithm>
#include <chrono>

namespace tracepick::hardware {
namespace {

ArvCamera* Cam(void* p) { return static_cast<ArvCamera*>(p); }

std::string TakeError(GError* e) {
  std::string m = e ? e->message : "unknown error";
  if (e) g_error_free(e);
  return m;
}

const char* BufferStatusName(ArvBufferStatus status) {
  switch (status) {
    case ARV_BUFFER_STATUS_SUCCESS: return "success";
    case ARV_BUFFER_STATUS_CLEARED: return "cleared";
    case ARV_BUFFER_STATUS_TIMEOUT: return "timeout";
    case ARV_BUFFER_STATUS_MISSING_PACKETS: return "missing packets";
    case ARV_BUFFER_STATUS_WRONG_PACKET_ID: return "wrong packet id";
    case ARV_BUFFER_STATUS_SIZE_MISMATCH: return "size mismatch";
    case ARV_BUFFER_STATUS_FILLING: return "filling";
    case ARV_BUFFER_STATUS_ABORTED: return "aborted";
    default: return "unknown";
  }
}

}  // namespace

AravisCamera::AravisCamera(const std::string& device, double timeout_s) : device_(device), timeout_s_(timeout_s) {
  GError* error = nullptr;
  ArvCamera* camera = arv_camera_new(device.empty() ? nullptr : device.c_str(), &error);
  if (!camera)
    throw CameraError("Aravis camera '" + (device.empty() ? std::string("<first>") : device) +
                      "': cannot open: " + TakeError(error));
  camera_ = camera;
}

AravisCamera::~AravisCamera() {
  if (camera_) g_object_unref(Cam(camera_));
}

std::string AravisCamera::model_name() const {
  GError* error = nullptr;
  const char* name = arv_camera_get_model_name(Cam(camera_), &error);
  if (!name) return "unknown (" + TakeError(error) + ")";
  return name;
}

perception::ColorImage AravisCamera::Grab() {
  struct Unref {
    ArvBuffer* b;
    ~Unref() {
      if (b) g_object_unref(b);
    }
  };
  // A GigE Vision frame can arrive incomplete (lost packets, a stream cleared under load): take
  // the next one, until the timeout.
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s_);
  ArvBuffer* buffer = nullptr;
  for (;;) {
    const double left = std::chrono::duration<double>(deadline - std::chrono::steady_clock::now()).count();
    GError* error = nullptr;
    buffer = arv_camera_acquisition(Cam(camera_), static_cast<guint64>(std::max(left, 0.01) * 1e6), &error);
    if (!buffer) throw CameraError("Aravis camera '" + device_ + "': acquisition failed: " + TakeError(error));
    const ArvBufferStatus status = arv_buffer_get_status(buffer);
    if (status == ARV_BUFFER_STATUS_SUCCESS) break;
    g_object_unref(buffer);
    if (std::chrono::steady_clock::now() >= deadline) {
      throw CameraError("Aravis camera '" + device_ + "': no complete frame within " + std::to_string(timeout_s_) +
                        " s (last buffer status " + BufferStatusName(status) + ")");
    }
  }
  Unref guard{buffer};
  const int w = arv_buffer_get_image_width(buffer);
  const int h = arv_buffer_get_image_height(buffer);
  const ArvPixelFormat format = arv_buffer_get_image_pixel_format(buffer);
  std::size_t size = 0;
  const auto* data = static_cast<const std::uint8_t*>(arv_buffer_get_image_data(buffer, &size));
  const std::size_t pixels = static_cast<std::size_t>(w) * static_cast<std::size_t>(h);
  perception::ColorImage image(w, h);
  std::vector<std::uint8_t>& out = image.mutable_data();
  if (format == ARV_PIXEL_FORMAT_MONO_8 && size >= pixels) {
    for (std::size_t i = 0; i < pixels; ++i) out[3 * i] = out[3 * i + 1] = out[3 * i + 2] = data[i];
  } else if ((format == ARV_PIXEL_FORMAT_RGB_8_PACKED || format == ARV_PIXEL_FORMAT_BGR_8_PACKED) && size >= 3 * pixels) {
    const bool bgr = format == ARV_PIXEL_FORMAT_BGR_8_PACKED;
    for (std::size_t i = 0; i < pixels; ++i) {
      out[3 * i] = data[3 * i + (bgr ? 2 : 0)];
      out[3 * i + 1] = data[3 * i + 1];
      out[3 * i + 2] = data[3 * i + (bgr ? 0 : 2)];
    }
  } else {
    char hex[16];
    std::snprintf(hex, sizeof hex, "0x%08x", static_cast<unsigned>(format));
    throw CameraError("Aravis camera '" + device_ + "': pixel format " + hex + " with " + std::to_string(size) +
                      " bytes for " + std::to_string(w) + "x" + std::to_string(h) +
                      " is not supported (Mono8, RGB8, BGR8)");
  }
  return image;
}

GenICamCameraBlock::GenICamCameraBlock(std::shared_ptr<AravisCamera> camera, double period) : camera_(std::move(camera)) {
  if (!camera_) throw std::invalid_argument("GenICamCameraBlock: no camera given");
  if (!(period > 0)) throw std::invalid_argument("GenICamCameraBlock: period " + std::to_string(period) + " must be > 0");
  image_ = DeclareAbstractState(perception::ColorImage(1, 1));
  DeclareAbstractStateOutputPort("image", image_);
  DeclarePeriodicUnrestrictedUpdateEvent(period, 0.0, &GenICamCameraBlock::Grab);
}

systems::EventStatus GenICamCameraBlock::Grab(const systems::Context&, systems::State* state) const {
  try {
    state->get_mutable_abstract_value<perception::ColorImage>(image_) = camera_->Grab();
  } catch (const std::exception& e) {
    return systems::EventStatus::Failed(e.what());
  }
  return systems::EventStatus::Succeeded();
}

}  // namespace tracepick::hardware
