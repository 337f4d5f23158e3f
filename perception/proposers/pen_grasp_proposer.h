#pragma once

#include <Eigen/Core>

#include "tracepick/perception/camera_intrinsics.h"
#include "tracepick/perception/depth_image.h"
#include "tracepick/perception/grasp_candidates.h"
#include "tracepick/systems/framework/leaf_system.h"

namespace tracepick::perception {

struct PenGraspProposerConfig {
  /// The jaw's largest opening (m): the pen gives no width, so the jaw opens fully.
  double jaw_max_opening{0.040};
  /// Disc (px) whose median depth is "the local depth" that converts the opening into pixels.
  int depth_radius_px{2};

  /// Throws std::invalid_argument naming the field.
  void Validate() const;
};

/// The `pen` baseline as a function: one suction candidate exactly at the ROI (quality 1) and one
/// jaw candidate there (theta 0, the pen gives no angle; width = the full opening in px at the
/// median depth near the ROI; quality 1). Both lists are empty when the ROI is outside the image
/// or there is no depth near it. Throws std::invalid_argument for misuse (CheckProposerInputs).
GraspCandidates ProposePenGrasps(const DepthImage& depth, const CameraIntrinsics& intrinsics,
                                 const Eigen::Vector2d& roi_center, const PenGraspProposerConfig& config = {});

/// "Pick exactly where the operator touched, no network" (issue #8 baseline `pen`), with the
/// proposer ports (grasp_candidates.h):
///
///   depth (DepthImage)              ──▶ ┌──────────────────┐
///   intrinsics (CameraIntrinsics)   ──▶ │ PenGraspProposer │ ──▶ top_k (GraspCandidates)
///   roi_center (vector 2: u, v px)  ──▶ └──────────────────┘
///
/// Stateless; misuse throws std::invalid_argument naming this block.
class PenGraspProposer final : public systems::LeafSystem {
 public:
  /// Throws std::invalid_argument for a bad config (naming the field).
  explicit PenGraspProposer(const PenGraspProposerConfig& config = {});

  const PenGraspProposerConfig& config() const { return config_; }

 private:
  void CalcTopK(const systems::Context& context, GraspCandidates* top_k) const;

  PenGraspProposerConfig config_;
};

}  // namespace tracepick::perception
