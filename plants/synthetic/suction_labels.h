#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "tracepick/perception/camera_intrinsics.h"
#include "tracepick/perception/dataset/labelme.h"
#include "tracepick/perception/depth_image.h"
#include "tracepick/perception/label_image.h"
#include "tracepick/plants/parts/part_type.h"
#include "tracepick/plants/plant_ports.h"

namespace tracepick::synthetic {

/// How suction labels are found on a part (computed once per part, in its frame P).
struct SuctionLabelParams {
  int candidates{1000};         ///< points sampled on the visual mesh (area-weighted), >= 1
  std::uint64_t seed{1};        ///< the sampling seed
  /// Only faces whose outward normal has a positive z in P (false: every face). The label only
  /// needs a face to be visible in some view, so the default samples all faces.
  bool up_facing_only{false};
  /// Gravity load the pad may carry, as a fraction of what it holds (lift accelerations and the
  /// solver's load noise take the rest): m g <= margin F and m g d <= margin F r, where F =
  /// strength / 255 x pad area x max_pressure_difference (the Bullet plant's holding force), r the
  /// pad radius and d the distance of the centre of mass from the pad axis (the plant's peel
  /// criterion, plants/bullet/cell_world.cc CheckBreak). In (0, 1].
  double load_margin{0.8};
  double max_pressure_difference{0.8e5};  ///< Pa, CellConfig::gripper's default
  int module_strength{255};               ///< 1 - 255
  double gravity{9.81};                   ///< m/s^2
  /// Approach check: rays along the outward normal from the pad rim (and centre), starting this
  /// far off the surface, must not hit the part (the pad would collide on the way in). m, > 0.
  double approach_clearance{0.001};
  int approach_rays{8};                   ///< rim rays, >= 3
  /// Points of one pad closer than this are thinned out (the better-ranked one stays). m, >= 0.
  double min_spacing{0.004};

  /// Throws std::invalid_argument naming the field and value.
  void Validate() const;
};

/// One point where a pad seals and holds: the contact p_P on the surface and the outward
/// surface normal n_P there (the pad axis is -n_P), in the part frame P (origin at the centre of
/// mass).
struct SuctionPoint {
  plants::PadSize pad{plants::PadSize::kLarge};
  Eigen::Vector3d p_P{Eigen::Vector3d::Zero()};
  Eigen::Vector3d n_P{Eigen::Vector3d::UnitZ()};
  double load_ratio{0.0};  ///< the larger of m g / F and m g d / (F r): 0 best, <= load_margin
};

/// A sampled point that is not a label for `pad`, and why (for the physics test and summaries).
struct RejectedPoint {
  plants::PadSize pad{plants::PadSize::kLarge};
  Eigen::Vector3d p_P{Eigen::Vector3d::Zero()};
  Eigen::Vector3d n_P{Eigen::Vector3d::UnitZ()};
  enum class Reason { kNoSeal, kOverload, kApproachBlocked } reason{Reason::kNoSeal};
};

struct PartSuctionLabels {
  std::string part;
  std::vector<SuctionPoint> points;     ///< sorted by pad (L, M, S), then by load_ratio
  std::vector<RejectedPoint> rejected;  ///< every candidate-pad pair that failed (not thinned ones)
  int CountFor(plants::PadSize pad) const;
};

/// Samples candidates on `part.visual_mesh`, and for each pad L/M/S keeps those where
/// plants::TestSuctionSeal (the test the Bullet plant attaches by) seals with the pad axis along
/// the inward normal, the load check above passes and the approach is free; ranks them by
/// load_ratio. Deterministic for params.seed. Throws std::invalid_argument for invalid params or
/// a part that fails PartType::Validate.
PartSuctionLabels ComputeSuctionLabels(const parts::PartType& part, const SuctionLabelParams& params = {});

/// Visibility test tolerances for ProjectSuctionLabels.
struct ProjectionParams {
  double depth_tolerance{0.003};  ///< m: |rendered depth - point's camera z| at its pixel
  int max_points_per_pad{30};     ///< best-ranked visible points kept per pad and part instance, >= 0
};

/// Thesis appendix A.1, eq. A.1-A.4 with the label known in P: p_C = X_WC^-1 X_WP p_P, projected
/// by K. A point is kept when it is in the image, its surface faces the camera, the part-id
/// image shows `part_id` at its pixel and the rendered (clean) depth there is within
/// depth_tolerance of p_C.z (not occluded). Returns LabelMe point shapes suctionL/M/S, in the
/// order of `labels.points`. Throws std::invalid_argument when depth / ids do not match K's size.
std::vector<perception::LabelMeShape> ProjectSuctionLabels(const PartSuctionLabels& labels, std::int32_t part_id,
                                                           const Eigen::Isometry3d& X_WP, const Eigen::Isometry3d& X_WC,
                                                           const perception::CameraIntrinsics& K,
                                                           const perception::DepthImage& depth,
                                                           const perception::LabelImage& ids,
                                                           const ProjectionParams& params = {});

perception::LabelKind SuctionLabelKind(plants::PadSize pad);

}  // namespace tracepick::synthetic
