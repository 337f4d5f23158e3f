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

namespace tracepick::synthetic {

/// The parallel jaw of models/ur10/ur10.urdf and how antipodal grasps are searched on a part
/// (computed once per part, in its frame P).
struct GraspLabelParams {
  double max_opening{0.040};       ///< m, the jaw stroke (finger inner faces 0 - 40 mm apart)
  double finger_width{0.020};      ///< m, across the closing direction
  double finger_thickness{0.010};  ///< m, along the closing direction
  double finger_length{0.060};     ///< m, along the approach
  /// The jaw opens this much wider than the part on each side before closing, m >= 0.
  double clearance{0.002};
  /// Smallest span between the contacts (a sliver is no grasp), m > 0.
  double min_width{0.003};
  /// Coulomb coefficient for the friction cone; < 0: the part's catalogue friction.
  double friction{-1.0};
  /// Only this share of the cone's half-angle atan(mu) is used (model and pose errors), (0, 1].
  double friction_margin{0.8};
  int candidates{2000};   ///< first contacts sampled on the visual mesh (area-weighted), >= 1
  std::uint64_t seed{1};  ///< the sampling seed
  /// Pairs whose centres are closer than this and whose axes differ by less than 10 deg are
  /// thinned out (the better-ranked one stays). m, >= 0.
  double min_spacing{0.003};

  /// Throws std::invalid_argument naming the field and value.
  void Validate() const;
};

/// An outside (graspO) antipodal grasp: the fingers close from outside onto p1 and p2 (the
/// material between them is the part), n1 / n2 the outward surface normals there, in P (origin
/// at the centre of mass).
struct GraspPair {
  Eigen::Vector3d p1_P{Eigen::Vector3d::Zero()};
  Eigen::Vector3d p2_P{Eigen::Vector3d::Zero()};
  Eigen::Vector3d n1_P{Eigen::Vector3d::UnitX()};
  Eigen::Vector3d n2_P{-Eigen::Vector3d::UnitX()};
  double width() const { return (p2_P - p1_P).norm(); }
  Eigen::Vector3d axis() const { return (p2_P - p1_P).normalized(); }
  /// Distance of the centre of mass from the closing axis (m): gravity's torque arm about the
  /// grasp, the ranking key (smaller is better).
  double com_offset{0.0};
};

struct PartGraspLabels {
  std::string part;
  std::vector<GraspPair> pairs;  ///< ranked by com_offset, best first
  int sampled{0};                ///< first contacts tried
  int too_wide{0};               ///< span + 2 clearance > max_opening
  int outside_cone{0};           ///< an axis outside a contact's friction cone
};

/// Samples a first contact p1 on `part.visual_mesh`, shoots a closing direction d from it into
/// the part (inside p1's friction cone) to where the ray leaves the solid (p2), and keeps the pair
/// when d also lies inside p2's friction cone (antipodal, thesis appendix A.1 / Nguyen), the span
/// fits the stroke with clearance and is at least min_width. The mesh must be closed with outward
/// normals (PartType::Validate). Deterministic for params.seed. Throws std::invalid_argument for
/// invalid params or a part that fails PartType::Validate.
PartGraspLabels ComputeGraspLabels(const parts::PartType& part, const GraspLabelParams& params = {});

/// Per-view tests for ProjectGraspLabels.
struct GraspProjectionParams {
  /// The jaw approaches along the camera's optical axis: the closing axis may tilt out of the
  /// image plane by at most this, rad.
  double max_axis_tilt{15.0 * M_PI / 180.0};
  /// How far the finger tips reach past the deeper contact along the approach, m >= 0.
  double tip_depth{0.002};
  /// A finger sample point is free when the rendered depth at its pixel is at least its depth
  /// minus this, m > 0.
  double depth_tolerance{0.001};
  int max_grasps{10};  ///< best-ranked grasps kept per part instance, >= 0
  void Validate() const;
};

/// Reprojects the pairs into one view (thesis appendix A.1 eq. A.1-A.4, as the suction labels):
/// a pair is kept when both contacts are in the image, its axis is within max_axis_tilt of the
/// image plane, the id image shows the part at the grasp centre (not occluded by another part)
/// and both fingers are free: sample points over each finger's cross-section (finger_width x
/// finger_thickness, outside its contact with `clearance`) at the tip depth, the contact depth and
/// the finger's top (finger_length above the tip) must not lie behind a rendered surface (the table, the bin, another part or this part
/// itself would be in the finger's way coming down along the view axis). `depth` is the clean
/// rendered depth. Returns LabelMe `graspO` lines p1 -> p2, at most params.max_grasps, in rank
/// order. Throws std::invalid_argument when depth / ids do not match K's size.
std::vector<perception::LabelMeShape> ProjectGraspLabels(const PartGraspLabels& labels, const GraspLabelParams& jaw,
                                                         std::int32_t part_id, const Eigen::Isometry3d& X_WP,
                                                         const Eigen::Isometry3d& X_WC,
                                                         const perception::CameraIntrinsics& K,
                                                         const perception::DepthImage& depth,
                                                         const perception::LabelImage& ids,
                                                         const GraspProjectionParams& params = {});

}  // namespace tracepick::synthetic
