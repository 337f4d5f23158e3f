#pragma once

#include <optional>

#include "tracepick/perception/camera_intrinsics.h"
#include "tracepick/perception/depth_image.h"
#include "tracepick/systems/framework/leaf_system.h"
#include "tracepick/systems/pick/grasp_pose_solver.h"

namespace tracepick::pick {

/// Where the predictor wants to pick: a pixel of the depth image and, for the jaw, the image-plane
/// angle of the closing direction.
struct PixelTarget {
  double u{0.0};
  double v{0.0};
  std::optional<double> jaw_angle;
};

/// The GraspPoseSolver as a block: turns a predicted pixel into the target pose of tcp_s or tcp.
///
///   depth (perception::DepthImage)          ──▶ ┌────────────────┐
///   intrinsics (perception::CameraIntrinsics) ─▶ │ GraspPoseBlock │ ──▶ grasp (GraspPoseResult)
///   X_RC (Eigen::Isometry3d)                 ──▶ │                │
///   target (PixelTarget)                     ──▶ └────────────────┘
///
/// The result is computed on demand and cached until an input changes. Data-dependent failures
/// (pixel outside the image, no valid depth, no plane) come back as the result's status with
/// zero vectors and identity poses, never NaN; misuse (an image whose size is not the
/// intrinsics', no jaw angle for the jaw) throws std::invalid_argument from Eval, naming this
/// block.
class GraspPoseBlock final : public systems::LeafSystem {
 public:
  explicit GraspPoseBlock(const GraspPoseSolverConfig& config = {});

  const GraspPoseSolver& solver() const { return solver_; }

 private:
  void CalcGrasp(const systems::Context& context, GraspPoseResult* grasp) const;

  GraspPoseSolver solver_;
};

}  // namespace tracepick::pick
