#pragma once

#include <vector>

#include <Eigen/Core>

#include "tracepick/perception/camera_intrinsics.h"
#include "tracepick/perception/depth_image.h"
#include "tracepick/perception/grasp_candidates.h"
#include "tracepick/systems/framework/leaf_system.h"

namespace tracepick::perception {

/// Parameters of the analytic proposer. Lengths in metres are lateral (across the optical axis)
/// and are converted to pixels at the median depth near the ROI (f = sqrt(fx fy)): the parts are
/// tens of mm tall at ~0.45 m, so one scale serves the whole search disc.
struct AnalyticGraspProposerConfig {
  // Where to look, and common rules.
  double search_radius{0.040};     ///< suction candidates lie within this of the ROI centre (m)
  /// A depth jump (m) between neighbouring pixels above this is an edge. 3 mm, not 4: the thin
  /// support gearwheel (4 mm) must stand out from the bin floor.
  double discontinuity{0.003};
  int roi_depth_radius_px{3};      ///< median disc for the ROI depth; the jaw seed is searched in it
  int top_k{5};                    ///< per list
  double min_quality{0.05};        ///< weaker candidates are dropped, except the best of each list
  int nms_min_distance_px{8};      ///< non-maximum suppression between kept candidates

  // Suction: a plane fit on the pad's footprint at grid pixels.
  int suction_stride_px{3};
  double pad_radius{0.015};        ///< the 30 mm ("L") pad
  /// No edge pixel (a step, or a hole next to the pixel) within this of the pad centre (m); the
  /// pad radius keeps the whole lip on one continuous, seen surface, which is what seals.
  double edge_margin{0.015};
  /// Where the 30 mm pad fits nowhere, the search is repeated for this pad radius (the 10 mm "M"
  /// pad), with an edge margin of its radius. 0 = the large pad only.
  double small_pad_radius{0.005};
  double min_pad_coverage{0.8};    ///< fraction of the pad disc with valid depth (holes are unknown)
  double flatness_sigma{0.0015};   ///< m, RMS plane residual scale
  double tilt_sigma{20.0 * 3.14159265358979323846 / 180.0};  ///< rad
  double max_tilt{60.0 * 3.14159265358979323846 / 180.0};    ///< rad: steeper patches are rejected
  double roi_sigma{0.015};         ///< m, closeness to the pen point

  // Parallel jaw: region growing from the ROI, PCA, finger free space (models/ur10/ur10.urdf).
  double jaw_max_opening{0.040};
  double jaw_clearance{0.010};     ///< m added to the part's width (both sides together)
  double finger_width{0.020};      ///< across the closing direction
  double finger_thickness{0.010};  ///< along the closing direction
  double finger_depth{0.015};      ///< how far below the top surface the fingers must reach
  double segment_radius{0.080};    ///< region growing stops this far from the seed (m)
  /// Closing directions tried, relative to the segment's minor axis (rad).
  std::vector<double> jaw_angle_offsets{0.0, 0.2617993877991494, -0.2617993877991494, 0.5235987755982988,
                                        -0.5235987755982988, 1.5707963267948966};
  /// Closing lines tried, shifted along the segment's major axis (m).
  std::vector<double> jaw_line_offsets{0.0, 0.005, -0.005, 0.010, -0.010};
  double angle_prior_weight{0.3};  ///< quality x (1 - weight sin^2 angle offset), in [0, 1]
  double centre_sigma{0.010};      ///< m, jaw centre to the segment centroid (or the ROI)
  /// Jaw candidates closer than nms_min_distance_px are both kept only if their angles differ by
  /// at least this (rad).
  double nms_angle{20.0 * 3.14159265358979323846 / 180.0};

  /// Throws std::invalid_argument naming the field and its value.
  void Validate() const;
};

/// The `analytic` baseline of issue #8: a deterministic geometric heuristic on the depth image
/// around the ROI (the pen point), no learning. Both lists are best first, qualities in [0, 1].
///
/// Depth is read through a 3 x 3 median (camera noise would otherwise look like edges), which also
/// fills speckle holes (>= 6 valid neighbours of 8); larger holes are unknown ground.
///
/// Both searches work on the segment: the surface connected to the ROI (region growing from the
/// valid pixel nearest the ROI over neighbour jumps <= discontinuity, up to segment_radius), i.e.
/// the face the pen touched, never the floor or a neighbouring part.
///
/// Suction. Candidate pixels of the segment on a grid (suction_stride_px) within search_radius of
/// the ROI. A pixel is rejected when an edge pixel (a neighbour jump > discontinuity, or a hole or
/// the image border next to it) lies within edge_margin, when less than min_pad_coverage of the
/// pad disc has depth, or when the plane fitted (PCA) to the pad disc's 3-D points tilts more than
/// max_tilt from the ray to the camera. Otherwise
///
///   quality = exp(-rms^2 / 2 flatness_sigma^2)     flatness: rms = RMS residual of the plane fit
///           * exp(-tilt^2 / 2 tilt_sigma^2)        alignment: tilt = normal vs the ray to the camera
///           * exp(-d^2 / 2 roi_sigma^2)            closeness: d = lateral distance to the pen point
///
/// followed by non-maximum suppression (nms_min_distance_px). The pad is the 30 mm one
/// (pad_radius); where it fits nowhere, the search is repeated with small_pad_radius as both the
/// pad's radius and the edge margin (the 10 mm pad on a face too narrow for the large one).
///
/// Jaw. 2-D PCA of the segment's lateral points gives a minor and a major axis. The jaw closes
/// along the minor axis (turned by jaw_angle_offsets) through the segment point nearest the
/// centroid (through the ROI when the segment reaches the growth limit or the image border: then
/// it is not one part), shifted by jaw_line_offsets along the major axis. For each such line:
/// - e, the extent of the segment under the fingers: points within finger_width / 2 of the line,
///   projected on it, plus one pixel; where the face ends in a hole (the band a stereo camera
///   loses at an edge) its edge is taken in the middle of the hole run;
/// - the opening w = e + jaw_clearance, centred on that extent;
/// - two finger footprints, finger_thickness x finger_width, just outside w / 2 on both sides; a
///   footprint pixel is free when it is a hole or at least finger_depth deeper than the face.
///
///   quality = fit * free_1^2 * free_2^2 * (1 - angle_prior_weight sin^2 offset) * exp(-c^2 / 2 centre_sigma^2)
///
/// with fit = 1 for w <= jaw_max_opening, falling linearly to 0 as e reaches jaw_max_opening (the
/// clearance is used up); free_i = the free fraction of footprint i; c = lateral distance of the
/// jaw centre from the centroid (or the ROI). width_px = w in pixels, not capped: a part too wide
/// for the jaw keeps its true width, with quality 0. theta follows GraspRectangle.
///
/// Empty lists when the ROI is outside the image or has no depth within roi_depth_radius_px.
/// Throws std::invalid_argument for a bad config, misuse (CheckProposerInputs) and intrinsics
/// with lens distortion (not modelled). Thread-safe, no randomness.
GraspCandidates ProposeAnalyticGrasps(const DepthImage& depth, const CameraIntrinsics& intrinsics,
                                      const Eigen::Vector2d& roi_center,
                                      const AnalyticGraspProposerConfig& config = {});

/// ProposeAnalyticGrasps as a block with the proposer ports (grasp_candidates.h):
///
///   depth (DepthImage)              ──▶ ┌───────────────────────┐
///   intrinsics (CameraIntrinsics)   ──▶ │ AnalyticGraspProposer │ ──▶ top_k (GraspCandidates)
///   roi_center (vector 2: u, v px)  ──▶ └───────────────────────┘
///
/// Stateless; misuse throws std::invalid_argument naming this block.
class AnalyticGraspProposer final : public systems::LeafSystem {
 public:
  /// Throws std::invalid_argument for a bad config (naming the field).
  explicit AnalyticGraspProposer(const AnalyticGraspProposerConfig& config = {});

  const AnalyticGraspProposerConfig& config() const { return config_; }

 private:
  void CalcTopK(const systems::Context& context, GraspCandidates* top_k) const;

  AnalyticGraspProposerConfig config_;
};

}  // namespace tracepick::perception
