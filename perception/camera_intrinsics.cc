#include "tracepick/perception/camera_intrinsics.h"

#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <string>

namespace tracepick::perception {
namespace {

constexpr double kPi = 3.14159265358979323846;

std::string Text(double value) {
  char buffer[32];
  std::snprintf(buffer, sizeof(buffer), "%.9g", value);
  return buffer;
}

[[noreturn]] void Throw(const std::string& problem) {
  throw std::invalid_argument("CameraIntrinsics: " + problem);
}

void CheckSize(const char* what, int value) {
  if (value < 1) Throw(std::string(what) + " must be >= 1, got " + std::to_string(value));
}

void CheckFocal(const char* what, double value) {
  if (!(value > 0.0) || !std::isfinite(value)) Throw(std::string(what) + " must be positive and finite, got " + Text(value));
}

void CheckFinite(const char* what, double value) {
  if (!std::isfinite(value)) Throw(std::string(what) + " must be finite, got " + Text(value));
}

std::string WindowText(int u0, int v0, int width, int height) {
  return "(u0, v0, width, height) = (" + std::to_string(u0) + ", " + std::to_string(v0) + ", " +
         std::to_string(width) + ", " + std::to_string(height) + ")";
}

}  // namespace

CameraIntrinsics::CameraIntrinsics(int width, int height, double fx, double fy, double cx, double cy,
                                   const BrownConradyCoefficients& distortion)
    : width_(width), height_(height), fx_(fx), fy_(fy), cx_(cx), cy_(cy), distortion_(distortion) {
  CheckSize("width", width);
  CheckSize("height", height);
  CheckFocal("fx", fx);
  CheckFocal("fy", fy);
  CheckFinite("cx", cx);
  CheckFinite("cy", cy);
  CheckFinite("distortion k1", distortion.k1);
  CheckFinite("distortion k2", distortion.k2);
  CheckFinite("distortion p1", distortion.p1);
  CheckFinite("distortion p2", distortion.p2);
  CheckFinite("distortion k3", distortion.k3);
}

CameraIntrinsics CameraIntrinsics::FromHorizontalFov(int width, int height, double hfov) {
  CheckSize("width", width);
  CheckSize("height", height);
  if (!(hfov > 0.0 && hfov < kPi)) Throw("the horizontal field of view must be in (0, pi) rad, got " + Text(hfov));
  const double f = 0.5 * width / std::tan(0.5 * hfov);
  return CameraIntrinsics(width, height, f, f, 0.5 * (width - 1), 0.5 * (height - 1));
}

CameraIntrinsics CameraIntrinsics::RealSenseD435iDepth1280x720() {
  return FromHorizontalFov(1280, 800, 87.0 * kPi / 180.0).Crop(0, 40, 1280, 720);
}

CameraIntrinsics CameraIntrinsics::RealSenseD435iDepth640x480() {
  return FromHorizontalFov(1280, 800, 87.0 * kPi / 180.0).Resize(768, 480).Crop(64, 0, 640, 480);
}

Eigen::Matrix3d CameraIntrinsics::K() const {
  Eigen::Matrix3d K;
  K << fx_, 0.0, cx_, 0.0, fy_, cy_, 0.0, 0.0, 1.0;
  return K;
}

double CameraIntrinsics::horizontal_fov() const {
  return std::atan((cx_ + 0.5) / fx_) + std::atan((width_ - 0.5 - cx_) / fx_);
}

double CameraIntrinsics::vertical_fov() const {
  return std::atan((cy_ + 0.5) / fy_) + std::atan((height_ - 0.5 - cy_) / fy_);
}

bool CameraIntrinsics::Contains(double u, double v) const {
  return u >= -0.5 && u < width_ - 0.5 && v >= -0.5 && v < height_ - 0.5;
}

void CameraIntrinsics::CheckNoDistortion(const char* method) const {
  if (has_distortion()) {
    throw std::logic_error(std::string("CameraIntrinsics::") + method +
                           ": Brown-Conrady distortion is not implemented; undistort the image first");
  }
}

PixelProjection CameraIntrinsics::Project(const Eigen::Vector3d& p_C) const {
  CheckNoDistortion("Project");
  if (!p_C.allFinite()) {
    Throw("Project: the point must be finite, got (" + Text(p_C.x()) + ", " + Text(p_C.y()) + ", " + Text(p_C.z()) + ")");
  }
  PixelProjection result;
  if (!(p_C.z() > 0.0)) return result;  // at or behind the camera plane: no image point
  result.in_front = true;
  result.uv = Eigen::Vector2d(fx_ * p_C.x() / p_C.z() + cx_, fy_ * p_C.y() / p_C.z() + cy_);
  // A point far off-axis at tiny z can overflow to inf: report it outside the image, not inf.
  if (!result.uv.allFinite()) {
    result.uv.setZero();
    return result;
  }
  result.in_image = Contains(result.uv.x(), result.uv.y());
  return result;
}

Eigen::Vector3d CameraIntrinsics::BackProject(double u, double v, double depth) const {
  CheckNoDistortion("BackProject");
  if (!std::isfinite(u) || !std::isfinite(v)) Throw("BackProject: the pixel must be finite, got (" + Text(u) + ", " + Text(v) + ")");
  if (!(depth > 0.0) || !std::isfinite(depth)) Throw("BackProject: the depth must be positive and finite, got " + Text(depth));
  return depth * RayAtUnitDepth(u, v);
}

CameraIntrinsics CameraIntrinsics::Crop(int u0, int v0, int width, int height) const {
  if (width < 1 || height < 1 || u0 < 0 || v0 < 0 || u0 > width_ - width || v0 > height_ - height) {
    Throw("Crop: the window " + WindowText(u0, v0, width, height) + " is not inside the " + std::to_string(width_) +
          " x " + std::to_string(height_) + " image");
  }
  return CameraIntrinsics(width, height, fx_, fy_, cx_ - u0, cy_ - v0, distortion_);
}

CameraIntrinsics CameraIntrinsics::Resize(int new_width, int new_height) const {
  CheckSize("Resize: the new width", new_width);
  CheckSize("Resize: the new height", new_height);
  const double sx = static_cast<double>(new_width) / width_;
  const double sy = static_cast<double>(new_height) / height_;
  return CameraIntrinsics(new_width, new_height, sx * fx_, sy * fy_, sx * (cx_ + 0.5) - 0.5, sy * (cy_ + 0.5) - 0.5,
                          distortion_);
}

CameraIntrinsics CameraIntrinsics::Scale(double factor) const {
  if (!(factor > 0.0) || !std::isfinite(factor)) Throw("Scale: the factor must be positive and finite, got " + Text(factor));
  const double w = std::round(width_ * factor);
  const double h = std::round(height_ * factor);
  if (w < 1.0 || h < 1.0 || w > 1e9 || h > 1e9) {
    Throw("Scale: the factor " + Text(factor) + " gives a " + Text(w) + " x " + Text(h) + " image");
  }
  return Resize(static_cast<int>(w), static_cast<int>(h));
}

}  // namespace tracepick::perception
