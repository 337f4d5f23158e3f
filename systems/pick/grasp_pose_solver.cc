#include "tracepick/systems/pick/grasp_pose_solver.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <string>
#include <vector>

#include <Eigen/Eigenvalues>

#include "tracepick/perception/camera_projection.h"

namespace tracepick::pick {
namespace {

using perception::CameraIntrinsics;
using perception::DepthImage;

constexpr double kPi = 3.14159265358979323846;
// Robust standard deviation of Gaussian data from its median absolute deviation.
constexpr double kMadToSigma = 1.4826;
// Plane refits until the inlier set stops changing: usually 1-2; a point on the band edge can
// flip back and forth, so the count is capped.
constexpr int kMaxRefits = 6;
// The middle/largest eigenvalue ratio below which the inliers are a line (noise-free collinear
// points still leave ~1e-12 from float depths); a 2-pixel-wide strip is ~1e-2.
constexpr double kCollinearRatio = 1e-8;

std::string Text(double value) {
  char buffer[32];
  std::snprintf(buffer, sizeof(buffer), "%.9g", value);
  return buffer;
}

[[noreturn]] void Throw(const std::string& problem) { throw std::invalid_argument("GraspPoseSolver: " + problem); }

double Median(std::vector<double>* values) {
  const std::size_t mid = values->size() / 2;
  std::nth_element(values->begin(), values->begin() + mid, values->end());
  const double upper = (*values)[mid];
  if (values->size() % 2 == 1) return upper;
  return 0.5 * (upper + *std::max_element(values->begin(), values->begin() + mid));
}

// PCA plane through the selected points: centroid, unit normal (smallest eigenvector) and the
// eigenvalues of the covariance in increasing order.
struct PlaneFit {
  Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
  Eigen::Vector3d normal = Eigen::Vector3d::UnitZ();
  Eigen::Vector3d eigenvalues = Eigen::Vector3d::Zero();
};

PlaneFit FitPlane(const std::vector<Eigen::Vector3d>& points, const std::vector<char>& selected) {
  PlaneFit fit;
  int n = 0;
  for (std::size_t k = 0; k < points.size(); ++k) {
    if (selected[k]) {
      fit.centroid += points[k];
      ++n;
    }
  }
  fit.centroid /= n;
  Eigen::Matrix3d covariance = Eigen::Matrix3d::Zero();
  for (std::size_t k = 0; k < points.size(); ++k) {
    if (selected[k]) {
      const Eigen::Vector3d d = points[k] - fit.centroid;
      covariance.noalias() += d * d.transpose();
    }
  }
  covariance /= n;
  // The iterative solver, not computeDirect: near-degenerate patches need its accuracy.
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eigen(covariance);
  fit.eigenvalues = eigen.eigenvalues();
  fit.normal = eigen.eigenvectors().col(0).normalized();
  return fit;
}

GraspPoseResult Failure(GraspPoseResult result, GraspPoseStatus status) {
  GraspPoseResult failed;  // zero vectors and identity poses
  failed.status = status;
  failed.tool = result.tool;
  failed.jaw_angle = result.jaw_angle;
  failed.radius_px = result.radius_px;
  failed.num_valid = result.num_valid;
  failed.num_inliers = result.num_inliers;
  return failed;
}

}  // namespace

const char* to_string(GraspTool tool) {
  switch (tool) {
    case GraspTool::kSuction: return "suction";
    case GraspTool::kJaw: return "jaw";
  }
  return "?";
}

const char* TcpFrameName(GraspTool tool) {
  switch (tool) {
    case GraspTool::kSuction: return "tcp_s";
    case GraspTool::kJaw: return "tcp";
  }
  return "?";
}

const char* to_string(GraspPoseStatus status) {
  switch (status) {
    case GraspPoseStatus::kOk: return "ok";
    case GraspPoseStatus::kPixelOutsideImage: return "pixel outside image";
    case GraspPoseStatus::kNoValidDepth: return "no valid depth";
    case GraspPoseStatus::kTooFewNeighbours: return "too few neighbours";
    case GraspPoseStatus::kDegeneratePlane: return "degenerate plane";
    case GraspPoseStatus::kNormalFacingAway: return "normal facing away";
  }
  return "?";
}

const char* GraspPoseResult::reason() const {
  switch (status) {
    case GraspPoseStatus::kOk:
      return "ok";
    case GraspPoseStatus::kPixelOutsideImage:
      return "the pixel is outside the depth image";
    case GraspPoseStatus::kNoValidDepth:
      return "the depth image has no valid depth around the pixel";
    case GraspPoseStatus::kTooFewNeighbours:
      return "too few valid depths (or plane inliers after outlier rejection) around the pixel";
    case GraspPoseStatus::kDegeneratePlane:
      return "the depths around the pixel do not define a plane (collinear, or as thick as they are wide)";
    case GraspPoseStatus::kNormalFacingAway:
      return "the fitted surface is seen edge-on or from behind, beyond the maximum view angle";
  }
  return "?";
}

GraspPoseSolver::GraspPoseSolver(const GraspPoseSolverConfig& config) : config_(config) {
  const GraspPoseSolverConfig& c = config_;
  if (!(c.pre_grasp_offset >= 0.0) || !std::isfinite(c.pre_grasp_offset)) {
    Throw("the pre-grasp offset must be finite and >= 0, got " + Text(c.pre_grasp_offset));
  }
  if (!(c.neighbourhood_radius > 0.0) || !std::isfinite(c.neighbourhood_radius)) {
    Throw("the neighbourhood radius must be positive and finite, got " + Text(c.neighbourhood_radius));
  }
  if (c.min_valid_neighbours < 3) {
    Throw("min_valid_neighbours must be >= 3 (a plane needs 3 points), got " + std::to_string(c.min_valid_neighbours));
  }
  if (!(c.outlier_threshold > 0.0) || !std::isfinite(c.outlier_threshold)) {
    Throw("the outlier threshold must be positive and finite, got " + Text(c.outlier_threshold));
  }
  if (!(c.min_inlier_band >= 0.0) || !std::isfinite(c.min_inlier_band)) {
    Throw("min_inlier_band must be finite and >= 0, got " + Text(c.min_inlier_band));
  }
  if (!(c.max_view_angle > 0.0 && c.max_view_angle < 0.5 * kPi)) {
    Throw("max_view_angle must be in (0, pi/2) rad, got " + Text(c.max_view_angle));
  }
  if (!(c.min_plane_aspect > 1.0) || !std::isfinite(c.min_plane_aspect)) {
    Throw("min_plane_aspect must be > 1 and finite, got " + Text(c.min_plane_aspect));
  }
}

double GraspPoseSolver::CanonicalJawAngle(double theta) {
  if (!std::isfinite(theta)) Throw("the jaw angle theta must be finite, got " + Text(theta));
  double wrapped = std::remainder(theta, kPi);  // [-pi/2, pi/2]
  if (wrapped <= -0.5 * kPi) wrapped += kPi;
  return wrapped;
}

GraspPoseResult GraspPoseSolver::Solve(double u, double v, const DepthImage& depth, const CameraIntrinsics& K,
                                       const Eigen::Isometry3d& X_RC, std::optional<double> theta) const {
  const GraspPoseSolverConfig& c = config_;
  if (!std::isfinite(u) || !std::isfinite(v)) Throw("the pixel must be finite, got (" + Text(u) + ", " + Text(v) + ")");
  if (c.tool == GraspTool::kJaw && !theta.has_value()) Throw("the jaw needs the grasp angle theta");
  if (depth.width() != K.width() || depth.height() != K.height()) {
    Throw("the depth image is " + std::to_string(depth.width()) + " x " + std::to_string(depth.height()) +
          " but the intrinsics are for " + std::to_string(K.width()) + " x " + std::to_string(K.height()));
  }
  if (K.has_distortion()) Throw("intrinsics with distortion are not supported; undistort the depth image first");
  perception::CheckRigidTransform("GraspPoseSolver", "X_RC", X_RC);

  GraspPoseResult result;
  result.tool = c.tool;
  result.jaw_angle = theta.has_value() ? CanonicalJawAngle(*theta) : 0.0;
  if (!K.Contains(u, v)) return Failure(result, GraspPoseStatus::kPixelOutsideImage);
  const int i0 = static_cast<int>(std::floor(u + 0.5));
  const int j0 = static_cast<int>(std::floor(v + 0.5));

  // The disc radius in pixels. In metres, it needs a depth first: the median of the smallest disc
  // (2, 4, ... 64 px) with any valid depth.
  double radius_px = c.neighbourhood_radius;
  if (c.radius_unit == RadiusUnit::kMetres) {
    float z0 = 0.0f;
    for (int probe = 2; probe <= 64 && z0 == 0.0f; probe *= 2) z0 = depth.MedianDepth(i0, j0, probe);
    if (z0 == 0.0f) return Failure(result, GraspPoseStatus::kNoValidDepth);
    radius_px = c.neighbourhood_radius * std::max(K.fx(), K.fy()) / z0;
    radius_px = std::min(radius_px, static_cast<double>(std::max(K.width(), K.height())));
  }
  result.radius_px = radius_px;

  // Valid depths in the disc, back-projected into C.
  const int reach = static_cast<int>(std::floor(radius_px));
  const double r2 = radius_px * radius_px;
  std::vector<Eigen::Vector3d> points;
  std::vector<double> scratch;
  points.reserve(static_cast<std::size_t>(2 * reach + 1) * (2 * reach + 1));
  for (int j = std::max(0, j0 - reach); j <= std::min(depth.height() - 1, j0 + reach); ++j) {
    for (int i = std::max(0, i0 - reach); i <= std::min(depth.width() - 1, i0 + reach); ++i) {
      const double di = i - i0;
      const double dj = j - j0;
      if (di * di + dj * dj > r2 || !depth.IsValid(i, j)) continue;
      points.push_back(static_cast<double>(depth(i, j)) * K.RayAtUnitDepth(i, j));
    }
  }
  const int n = static_cast<int>(points.size());
  result.num_valid = n;
  if (n == 0) return Failure(result, GraspPoseStatus::kNoValidDepth);
  if (n < c.min_valid_neighbours) return Failure(result, GraspPoseStatus::kTooFewNeighbours);

  scratch.resize(n);
  for (int k = 0; k < n; ++k) scratch[k] = points[k].z();
  const double z_median = Median(&scratch);

  const Eigen::Vector3d ray = K.RayAtUnitDepth(u, v);
  Eigen::Vector3d normal_C;  // outward: towards the camera's side
  Eigen::Vector3d p_CT;
  if (c.approach == ApproachMode::kCameraAxis) {
    normal_C = -Eigen::Vector3d::UnitZ();
    p_CT = z_median * ray;
    result.num_inliers = n;
  } else {
    // Depth gate about the median: drops background and flying pixels before any fit.
    for (int k = 0; k < n; ++k) scratch[k] = std::abs(points[k].z() - z_median);
    const double z_band = std::max(c.outlier_threshold * kMadToSigma * Median(&scratch), c.min_inlier_band);
    std::vector<char> gated(n), inlier(n);
    int num_inliers = 0;
    for (int k = 0; k < n; ++k) {
      gated[k] = std::abs(points[k].z() - z_median) <= z_band;
      inlier[k] = gated[k];
      num_inliers += gated[k];
    }
    if (num_inliers < c.min_valid_neighbours) {
      result.num_inliers = num_inliers;
      return Failure(result, GraspPoseStatus::kTooFewNeighbours);
    }

    // Refit on the points within the robust residual band of the last plane, until the set
    // settles. Points the gate kept may come back in, so a bad first fit does not stick.
    PlaneFit fit = FitPlane(points, inlier);
    std::vector<double> residual(n, 0.0);
    for (int iteration = 0; iteration < kMaxRefits; ++iteration) {
      scratch.clear();
      for (int k = 0; k < n; ++k) {
        if (!gated[k]) continue;
        residual[k] = std::abs(fit.normal.dot(points[k] - fit.centroid));
        scratch.push_back(residual[k]);
      }
      const double band = std::max(c.outlier_threshold * kMadToSigma * Median(&scratch), c.min_inlier_band);
      bool changed = false;
      num_inliers = 0;
      for (int k = 0; k < n; ++k) {
        const char in = gated[k] && residual[k] <= band;
        changed |= in != inlier[k];
        inlier[k] = in;
        num_inliers += in;
      }
      if (num_inliers < c.min_valid_neighbours) {
        result.num_inliers = num_inliers;
        return Failure(result, GraspPoseStatus::kTooFewNeighbours);
      }
      if (!changed) break;
      fit = FitPlane(points, inlier);
    }
    result.num_inliers = num_inliers;

    const Eigen::Vector3d& lambda = fit.eigenvalues;
    const double aspect2 = c.min_plane_aspect * c.min_plane_aspect;
    if (!(lambda(1) > aspect2 * std::max(lambda(0), 0.0)) || !(lambda(1) > kCollinearRatio * lambda(2)) ||
        !fit.normal.allFinite()) {
      return Failure(result, GraspPoseStatus::kDegeneratePlane);
    }
    // The camera sees the surface's front: orient the normal towards the camera (at the origin).
    normal_C = fit.normal.dot(fit.centroid) > 0.0 ? Eigen::Vector3d(-fit.normal) : fit.normal;
    const double cos_view = -normal_C.dot(ray) / ray.norm();
    if (!(cos_view >= std::cos(c.max_view_angle))) return Failure(result, GraspPoseStatus::kNormalFacingAway);
    // The pixel's ray meets the plane at z-depth t (ray has z = 1).
    const double t = normal_C.dot(fit.centroid) / normal_C.dot(ray);
    if (!(t > 0.0) || !std::isfinite(t)) return Failure(result, GraspPoseStatus::kDegeneratePlane);
    p_CT = t * ray;
    result.plane_rms = std::sqrt(std::max(lambda(0), 0.0));
  }

  // Axes in C. z: into the surface. x: the direction on the plane perpendicular to z whose image
  // at (u, v) runs along (cos theta, sin theta): the plane through the camera centre containing
  // the ray and that image direction (normal m) cuts the tool plane along x.
  const Eigen::Vector3d z_C = -normal_C;
  const double a = result.jaw_angle;
  const Eigen::Vector3d image_direction(std::cos(a) / K.fx(), std::sin(a) / K.fy(), 0.0);
  const Eigen::Vector3d m = ray.cross(image_direction);
  Eigen::Vector3d x_C = z_C.cross(m);
  const double x_norm = x_C.norm();
  if (!(x_norm > 1e-12 * m.norm())) return Failure(result, GraspPoseStatus::kDegeneratePlane);
  x_C /= x_norm;
  // Sign: moving along x must move the image point along +(cos theta, sin theta). The pixel
  // velocity of a point p moving along x is (fx (x_x p_z - p_x x_z), fy (x_y p_z - p_y x_z)) / p_z^2.
  const double du = K.fx() * (x_C.x() * p_CT.z() - p_CT.x() * x_C.z());
  const double dv = K.fy() * (x_C.y() * p_CT.z() - p_CT.y() * x_C.z());
  if (du * std::cos(a) + dv * std::sin(a) < 0.0) x_C = -x_C;
  const Eigen::Vector3d y_C = z_C.cross(x_C);

  Eigen::Matrix3d R_CT;
  R_CT.col(0) = x_C;
  R_CT.col(1) = y_C;
  R_CT.col(2) = z_C;

  result.p_RT = X_RC * p_CT;
  result.X_RT.linear() = X_RC.linear() * R_CT;
  result.X_RT.translation() = result.p_RT;
  result.X_RT_pre = result.X_RT;
  result.X_RT_pre.translation() = result.p_RT - c.pre_grasp_offset * result.X_RT.linear().col(2);
  result.normal_R = X_RC.linear() * normal_C;
  result.depth = p_CT.z();
  result.view_angle = std::acos(std::clamp(-normal_C.dot(p_CT) / p_CT.norm(), -1.0, 1.0));
  if (!result.X_RT.matrix().allFinite() || !result.X_RT_pre.matrix().allFinite()) {
    return Failure(result, GraspPoseStatus::kDegeneratePlane);
  }
  result.status = GraspPoseStatus::kOk;
  return result;
}

}  // namespace tracepick::pick
