#pragma once

#include <optional>

#include <Eigen/Geometry>

#include "tracepick/perception/camera_intrinsics.h"
#include "tracepick/perception/depth_image.h"

namespace tracepick::pick {

/// Which gripper tool picks: the vacuum pad (TCP frame "tcp_s") or the parallel jaw ("tcp").
enum class GraspTool { kSuction, kJaw };

/// "suction" or "jaw".
const char* to_string(GraspTool tool);
/// The TCP frame of the tool in the robot model: "tcp_s" or "tcp".
const char* TcpFrameName(GraspTool tool);

/// Where the tool's approach axis (its z axis) comes from.
enum class ApproachMode {
  /// Against the surface normal of a robust plane fitted around the pixel: the pad seals on a
  /// slope, the jaw closes square to the face.
  kSurfaceNormal,
  /// Along the camera's optical axis, whatever the surface: the thesis's behaviour (the robot
  /// keeps the pre-grasp orientation and only the depth is measured).
  kCameraAxis,
};

/// The unit of GraspPoseSolverConfig::neighbourhood_radius.
enum class RadiusUnit {
  kPixels,
  /// Converted to pixels at the median depth near the pixel (the radius a fronto-parallel disc of
  /// that size would span there), so the patch keeps its physical size whatever the distance.
  kMetres,
};

/// Why a pose was (not) found. Every status but kOk leaves the result's vectors zero and its poses
/// identity (never NaN).
enum class GraspPoseStatus {
  kOk,
  kPixelOutsideImage,  ///< (u, v) is not on a pixel of the image
  kNoValidDepth,       ///< no valid depth within the neighbourhood
  kTooFewNeighbours,   ///< fewer valid (or, after outlier rejection, inlier) depths than min_valid_neighbours
  kDegeneratePlane,    ///< the inliers are (nearly) collinear or no thinner across than along: no plane
  kNormalFacingAway,   ///< the fitted plane is seen edge-on or from behind (view angle > max_view_angle)
};

/// "ok", "pixel outside image", ... (short name).
const char* to_string(GraspPoseStatus status);

struct GraspPoseSolverConfig {
  GraspTool tool = GraspTool::kSuction;
  ApproachMode approach = ApproachMode::kSurfaceNormal;
  /// Distance (m) of the pre-grasp pose behind the target along -z_T. The thesis's pre-grasp pose
  /// is ~30 mm above the pen point (4.3.1).
  double pre_grasp_offset = 0.03;
  /// Disc of pixels around (u, v) whose depths give the median depth and the plane fit.
  double neighbourhood_radius = 10.0;
  RadiusUnit radius_unit = RadiusUnit::kPixels;
  /// Fewest valid depths in the disc, and fewest plane inliers after outlier rejection (>= 3).
  int min_valid_neighbours = 12;
  /// Outlier rejection, in robust standard deviations (1.4826 x median absolute deviation): first
  /// of the depths about their median (drops background and flying pixels), then of the plane
  /// residuals, refitting until the inlier set settles.
  double outlier_threshold = 3.0;
  /// The inlier band is never narrower than this (m): noise-free data has a zero deviation.
  double min_inlier_band = 0.001;
  /// Largest angle (rad) between the fitted outward normal and the ray back to the camera. Near
  /// 90 deg the surface is seen edge-on, its depth is unreliable and the normal cannot be trusted.
  double max_view_angle = 80.0 * 3.14159265358979323846 / 180.0;
  /// A plane needs its in-plane spread (sqrt of the middle eigenvalue of the inliers' covariance)
  /// to exceed its thickness (sqrt of the smallest) by at least this factor (> 1).
  double min_plane_aspect = 1.5;
};

/// The solver's answer. All positions in metres, in the robot base frame R.
struct GraspPoseResult {
  GraspPoseStatus status = GraspPoseStatus::kNoValidDepth;
  GraspTool tool = GraspTool::kSuction;

  bool ok() const { return status == GraspPoseStatus::kOk; }
  /// A sentence saying why there is no pose (or "ok").
  const char* reason() const;
  /// "tcp_s" or "tcp": the frame X_RT is the target of (for the IK).
  const char* tcp_frame() const { return TcpFrameName(tool); }

  /// The surface point under the pixel: the TCP's target position (origin of X_RT).
  Eigen::Vector3d p_RT = Eigen::Vector3d::Zero();
  /// Target pose of the TCP: z = approach direction, into the surface; for the jaw, x = closing
  /// direction (see GraspPoseSolver); y = z x x.
  Eigen::Isometry3d X_RT = Eigen::Isometry3d::Identity();
  /// X_RT moved back by pre_grasp_offset along -z_T, same orientation.
  Eigen::Isometry3d X_RT_pre = Eigen::Isometry3d::Identity();
  /// Outward unit surface normal (towards the camera's side), = -z_T. In kCameraAxis mode it is
  /// minus the optical axis, as the surface is not fitted.
  Eigen::Vector3d normal_R = Eigen::Vector3d::Zero();
  /// RMS distance (m) of the inliers from the fitted plane; 0 in kCameraAxis mode.
  double plane_rms = 0.0;
  /// z-depth (m) of p_RT in the camera frame.
  double depth = 0.0;
  /// Angle (rad) between normal_R and the direction from p_RT back to the camera.
  double view_angle = 0.0;
  /// The canonical jaw angle used (rad, in (-pi/2, pi/2]); 0 for suction without an angle.
  double jaw_angle = 0.0;
  /// The neighbourhood: its radius in pixels, its valid depths, and the plane inliers among them.
  double radius_px = 0.0;
  int num_valid = 0;
  int num_inliers = 0;
};

/// The pose solver of the pick (issue #4 item 6, thesis 4.3.1): from a predicted pixel (u, v) (and
/// for the jaw the predicted angle theta), the depth image, its intrinsics K and the camera pose
/// X_RC, the target and pre-grasp poses of tcp_s or tcp in the robot base frame.
///
/// The thesis took the depth of the single predicted pixel and kept the camera's orientation; here
/// the depth comes from the valid neighbours (median, or a plane fitted to them by PCA with outlier
/// rejection, intersected with the pixel's ray), so holes and noise at the pixel do not matter,
/// and in kSurfaceNormal mode the tool approaches square to the surface.
///
/// The jaw angle theta is the image-plane angle of the closing direction, as the FCN predicts it
/// (from sin 2 theta and cos 2 theta): the direction (cos theta, sin theta) in (u, v) pixels, i.e.
/// measured from +u towards +v (clockwise on screen, as v points down). The jaw's x axis is the
/// direction on the fitted plane (or, in kCameraAxis mode, the plane perpendicular to the optical
/// axis) whose image at (u, v) runs along that direction, so the fingers close along the line the
/// network drew, exactly, whatever the perspective or tilt. A parallel jaw is symmetric: theta and
/// theta + pi are the same grasp. The canonical choice is theta wrapped into (-pi/2, pi/2], so the
/// x axis always images with a non-negative u component (+v at theta = pi/2), and theta, theta + pi
/// give the same X_RT. The IK may still turn the tool by pi about z_T to suit the wrist. Suction has
/// no preferred yaw: its x axis follows theta when one is given, otherwise the image's +u direction
/// (theta = 0); solve its IK with a free yaw.
class GraspPoseSolver {
 public:
  /// Throws std::invalid_argument naming the value for a negative or non-finite pre-grasp offset,
  /// a radius that is not positive and finite, min_valid_neighbours < 3, an outlier threshold that
  /// is not positive and finite, a negative or non-finite min_inlier_band, a max_view_angle outside
  /// (0, pi/2), or a min_plane_aspect that is not > 1 and finite.
  explicit GraspPoseSolver(const GraspPoseSolverConfig& config = {});

  const GraspPoseSolverConfig& config() const { return config_; }

  /// Solves for the pixel (u, v) (sub-pixel allowed; the neighbourhood is centred on the nearest
  /// pixel). Data-dependent failures come back as the result's status. Throws std::invalid_argument
  /// for API misuse: non-finite u, v or theta, no theta for the jaw, a depth image whose size is not
  /// K's, intrinsics with distortion, or an X_RC that is not a rigid transform.
  GraspPoseResult Solve(double u, double v, const perception::DepthImage& depth, const perception::CameraIntrinsics& K,
                        const Eigen::Isometry3d& X_RC, std::optional<double> theta = std::nullopt) const;

  /// theta wrapped into (-pi/2, pi/2] (the parallel jaw's symmetry). Throws std::invalid_argument
  /// for a non-finite angle.
  static double CanonicalJawAngle(double theta);

 private:
  GraspPoseSolverConfig config_;
};

}  // namespace tracepick::pick
