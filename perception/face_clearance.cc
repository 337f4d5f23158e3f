#include "tracepick/perception/face_clearance.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <utility>

#include <Eigen/Eigenvalues>

#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

namespace tracepick::perception {

namespace {

// The plane n . p = offset (|n| = 1) closest in the least-squares sense to the points with keep[i].
std::pair<Eigen::Vector3d, double> FitPlane(const std::vector<Eigen::Vector3d>& points, const std::vector<bool>& keep) {
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  int n = 0;
  for (std::size_t i = 0; i < points.size(); ++i) {
    if (keep[i]) mean += points[i], ++n;
  }
  mean /= std::max(n, 1);
  Eigen::Matrix3d scatter = Eigen::Matrix3d::Zero();
  for (std::size_t i = 0; i < points.size(); ++i) {
    if (keep[i]) scatter += (points[i] - mean) * (points[i] - mean).transpose();
  }
  const Eigen::Vector3d normal = Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(scatter).eigenvectors().col(0);
  return {normal, normal.dot(mean)};
}

}  // namespace

FaceClearance::FaceClearance(const DepthImage& depth, const CameraIntrinsics& K, int u, int v, int window_radius_px,
                             double plane_tolerance, SurfaceRegionOptions options) {
  if (depth.width() != K.width() || depth.height() != K.height()) {
    throw std::invalid_argument("FaceClearance: the depth image is " + std::to_string(depth.width()) + "x" +
                                std::to_string(depth.height()) + ", the intrinsics " + std::to_string(K.width()) +
                                "x" + std::to_string(K.height()));
  }
  if (window_radius_px < 0) {
    throw std::invalid_argument("FaceClearance: window_radius_px must be >= 0, got " + std::to_string(window_radius_px));
  }
  if (!(plane_tolerance >= 0.0) || !std::isfinite(plane_tolerance)) {
    throw std::invalid_argument("FaceClearance: plane_tolerance must be >= 0 and finite, got " +
                                std::to_string(plane_tolerance));
  }
  options.max_radius_px = window_radius_px;
  const SurfaceRegion region(depth, u, v, options);
  if (region.empty()) return;
  // One pixel of margin all round, off the face, so the window's edge bounds it too.
  u0_ = u - window_radius_px - 1;
  v0_ = v - window_radius_px - 1;
  width_ = height_ = 2 * window_radius_px + 3;
  std::vector<Eigen::Vector2i> pixels;  // (column, row) in the window
  std::vector<Eigen::Vector3d> points;  // camera frame
  for (int r = 0; r < height_; ++r) {
    for (int c = 0; c < width_; ++c) {
      if (!region.Contains(u0_ + c, v0_ + r)) continue;
      pixels.emplace_back(c, r);
      points.push_back(depth(u0_ + c, v0_ + r) * K.RayAtUnitDepth(u0_ + c, v0_ + r));
    }
  }
  std::vector<bool> keep(points.size(), true);
  if (plane_tolerance > 0.0 && points.size() >= 3) {
    // Twice: the first fit leans towards the step's far side, the refit does not.
    for (int pass = 0; pass < 2; ++pass) {
      const auto [normal, offset] = FitPlane(points, keep);
      for (std::size_t i = 0; i < points.size(); ++i) keep[i] = std::abs(normal.dot(points[i]) - offset) <= plane_tolerance;
      if (std::count(keep.begin(), keep.end(), true) < 3) break;
    }
  }
  cv::Mat mask(height_, width_, CV_8U, cv::Scalar(0));
  for (std::size_t i = 0; i < pixels.size(); ++i) {
    if (keep[i]) mask.at<std::uint8_t>(pixels[i].y(), pixels[i].x()) = 255;
  }
  cv::Mat distance_px;
  cv::distanceTransform(mask, distance_px, cv::DIST_L2, cv::DIST_MASK_PRECISE);
  clearance_.assign(static_cast<std::size_t>(width_) * height_, 0.0f);
  for (int r = 0; r < height_; ++r) {
    for (int c = 0; c < width_; ++c) {
      if (mask.at<std::uint8_t>(r, c) == 0) continue;
      const double metres_per_px = depth(u0_ + c, v0_ + r) / K.fx();
      const double m = std::max(0.0, distance_px.at<float>(r, c) - 0.5) * metres_per_px;
      clearance_[static_cast<std::size_t>(r) * width_ + c] = static_cast<float>(m);
      max_ = std::max(max_, m);
      ++size_;
    }
  }
}

// Every face pixel is at least half a pixel from the boundary, so only off-face pixels read 0.
bool FaceClearance::Contains(int u, int v) const { return At(u, v) > 0.0; }

double FaceClearance::At(int u, int v) const {
  const int c = u - u0_, r = v - v0_;
  if (c < 0 || r < 0 || c >= width_ || r >= height_) return 0.0;
  return clearance_[static_cast<std::size_t>(r) * width_ + c];
}

std::vector<Eigen::Vector2i> FaceClearance::CentresFor(double radius, const Eigen::Vector2d& near,
                                                       double max_distance_px) const {
  struct Centre {
    Eigen::Vector2i pixel;
    float clearance;
    double distance;
  };
  std::vector<Centre> centres;
  for (int r = 0; r < height_; ++r) {
    for (int c = 0; c < width_; ++c) {
      const float m = clearance_[static_cast<std::size_t>(r) * width_ + c];
      if (m <= 0.0f || m < radius) continue;
      const Eigen::Vector2i pixel(u0_ + c, v0_ + r);
      const double distance = (pixel.cast<double>() - near).norm();
      if (distance <= max_distance_px) centres.push_back({pixel, m, distance});
    }
  }
  std::sort(centres.begin(), centres.end(), [](const Centre& a, const Centre& b) {
    return a.clearance != b.clearance ? a.clearance > b.clearance : a.distance < b.distance;
  });
  std::vector<Eigen::Vector2i> pixels;
  pixels.reserve(centres.size());
  for (const Centre& centre : centres) pixels.push_back(centre.pixel);
  return pixels;
}

}  // namespace tracepick::perception
