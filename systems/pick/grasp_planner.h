#pragma once

#include <cmath>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "tracepick/perception/grasp_candidates.h"
#include "tracepick/perception/surface_region.h"
#include "tracepick/plants/plant_ports.h"
#include "tracepick/systems/framework/leaf_system.h"
#include "tracepick/systems/pick/depth_clearance.h"
#include "tracepick/systems/pick/grasp_pose_solver.h"
#include "tracepick/systems/pick/gripper_policy.h"
#include "tracepick/systems/pick/pick_motion_planner.h"

namespace tracepick::pick {

/// One executable grasp: a candidate turned into TCP poses, a gripper setting, the joint
/// configuration at the pre-grasp pose and the approach as a dense joint path.
struct GraspPlan {
  GraspTool tool{GraspTool::kSuction};
  plants::PadSize pad{plants::PadSize::kLarge};  ///< suction only
  int candidate{0};          ///< index in its proposer list (suction or grasp); -1: the touched point
  double u{0.0}, v{0.0};     ///< the candidate's pixel
  double theta{0.0};         ///< jaw closing direction in the image (rad)
  double quality{0.0};       ///< as proposed
  double score{0.0};         ///< what the policy sorted by
  Eigen::Vector3d p_RS{Eigen::Vector3d::Zero()};      ///< the surface point under the pixel
  Eigen::Vector3d normal_R{Eigen::Vector3d::UnitZ()};  ///< outward surface normal there
  Eigen::Isometry3d X_RT{Eigen::Isometry3d::Identity()};      ///< TCP (tcp_s / tcp) at the grip
  Eigen::Isometry3d X_RT_pre{Eigen::Isometry3d::Identity()};  ///< TCP at the pre-grasp pose
  double jaw_opening_m{0.04};  ///< jaw gap for the approach (jaw only)
  double grip_depth_m{0.0};    ///< how far the jaw tips go below the surface point (jaw only)
  motion::Vector6d q_pre{motion::Vector6d::Zero()};
  /// The arm above the pre-grasp pose (GraspPlannerConfig::descent_distance farther back along
  /// the approach, same yaw): the move there goes through it, so the tool comes down onto the
  /// part instead of sweeping sideways through its neighbours. Equals q_pre when unreachable.
  motion::Vector6d q_above{motion::Vector6d::Zero()};
  std::vector<Eigen::VectorXd> approach;  ///< dense joint path pre-grasp -> grip (q_pre first)
  /// "suction_L", "suction_M", "suction_S" or "jaw" (the gripper names of trials.jsonl).
  std::string GripperName() const;
  /// The TCP frame of the tool: "tcp_s" or "tcp".
  const char* tcp_frame() const { return TcpFrameName(tool); }
};

/// The grasp planner's answer for one capture.
struct GraspPlans {
  enum class Status {
    kOk,
    kNoFrame,        ///< the camera delivered no depth (frame dropped)
    kNoCandidates,   ///< the proposer found nothing the policy may use
    kNoFeasible,     ///< candidates, but none has a pose, a reachable collision-free IK and approach
  };
  Status status{Status::kNoCandidates};
  std::string message;             ///< why (with the first rejections) when not ok
  std::vector<GraspPlan> plans;    ///< best first, at most GraspPlannerConfig::max_plans
  std::vector<std::string> rejected;  ///< one line per refused candidate: which and why
  /// The frame the plans were made from (kept for reports; shared, not copied).
  std::shared_ptr<const plants::CameraFrame> frame;
  bool ok() const { return status == Status::kOk; }
};
const char* to_string(GraspPlans::Status status);

struct GraspPlannerConfig {
  GripperPolicy gripper{GripperPolicy::kBestQuality};
  PadPolicy pad{PadPolicy::kAuto};
  /// Jaw candidates' quality is multiplied by this before merging with suction (kBestQuality):
  /// different networks' qualities are not on one scale.
  double jaw_quality_weight{1.0};
  /// Pose solver settings (tool and radius are set per candidate).
  GraspPoseSolverConfig pose;
  /// The pre-grasp pose is this far back from the grip along the approach (m).
  double pre_grasp_distance{0.04};
  /// The descent onto the pre-grasp pose starts this much farther back (m): a joint move from
  /// the capture pose straight to the pre-grasp pose can swing the gripper through parts next to
  /// the target. 0: no descent waypoint.
  double descent_distance{0.10};
  /// Where the approach ends, past the measured surface (m; negative: short of it). The plant's
  /// vacuum seals with the surface up to 2 mm in front of the lip, and after the seal the pad
  /// no longer touches the part, so pressing on would drive the part into what it lies on: stop
  /// just short, and the depth's ~1 mm error still lands within the seal range.
  double suction_press{-0.0005};
  /// When the straight-down approach is blocked (a wall, the arm), the pad axis may tilt this far
  /// (rad) from the surface normal, tried in this many directions (the seal tolerates ~30 deg).
  double suction_max_tilt{0.26};
  int suction_tilt_directions{6};
  /// Largest plane residual (m RMS) over a pad's disc for that pad to count as flat. Above the
  /// camera's noise: the D435's depth noise is ~0.8 mm RMS at 0.45 m.
  double pad_flatness_rms{0.002};
  /// Fewest plane inliers, as a share of the disc's valid depths, for a flat pad disc.
  double pad_min_inlier_share{0.9};
  /// When the pad does not fit at the candidate's pixel, it is tried on rings pad_search_step
  /// apart out to pad_search_radius (m) around it, pad_search_directions each; the nearest fit
  /// is used.
  double pad_search_radius{0.012};
  double pad_search_step{0.004};
  int pad_search_directions{8};
  /// Where neither the pixel nor the rings fit, the pad is tried at up to this many positions
  /// (a millimetre apart) where its circle fits on a face the search disc touches, the roomiest
  /// first (perception::FaceClearance): a small face's windows are narrower than the rings' step.
  /// 0 = off.
  int pad_clearance_tries{8};
  /// Room a small pad wants around it (m): a pad narrower than this is placed, among the
  /// positions it fits within pad_search_radius, where this circle (+ rim_margin) has the fewest
  /// points off the surface (a farther one only when it misses at least 3 of rim_samples fewer):
  /// towards the middle of the face, nearer the part's centre of mass (less peel moment) and
  /// away from a pocket's walls or a shaft. For a gripper whose small cups sit flush in a wider
  /// holder it must be at least that holder's radius. 0 = off (the first position that fits).
  double small_pad_room_radius{0.015};
  /// How the touched surface is told apart from its neighbours in the depth image (below).
  perception::SurfaceRegionOptions surface_region;
  /// Suction candidates' scores are multiplied by these for the pad that fits them, so a
  /// candidate the 30 mm pad fits comes before a slightly better one only a small pad fits:
  /// the 10 mm pad holds 1/9 of the force and 1/27 of the peel moment of the 30 mm one.
  double pad_weight_medium{0.5};
  double pad_weight_small{0.25};
  /// Pads whose holding force (pad area x pad_pressure_difference) is below this (N) are not
  /// used: set it from the heaviest part the cell handles x g x a safety factor (a vacuum
  /// gripper cannot weigh a part before lifting it). 0 = any pad.
  double min_pad_holding_force{0.0};
  double pad_pressure_difference{0.8e5};  ///< Pa at full strength (the gripper's ejector)
  /// The pad's rim must lie on the surface, as the plant's seal test demands: rim_samples points
  /// on the pad's circle in the fitted plane are looked up in the depth image; each must be within
  /// rim_tolerance (m) of the plane (a hole or an edge counts as a miss); at most rim_max_misses
  /// may miss (noise).
  int rim_samples{36};
  double rim_tolerance{0.0015};
  int rim_max_misses{2};
  /// The rim is checked this much (m) outside the pad's radius: a pixel is ~1.2 mm at 0.45 m,
  /// and a pad whose lip overlaps a bore or an edge by half a millimetre does not seal.
  double rim_margin{0.0015};
  /// Jaw: clearance added to each side of the proposed width (m, as far as the opening allows),
  /// the least total clearance (m) for a part to count as fitting, and the jaw's range (m).
  double jaw_clearance{0.006};
  double jaw_min_clearance{0.002};
  double jaw_max_opening{0.04};
  /// Jaw: the closing direction is also tried every jaw_angle_step (rad) up to a quarter turn
  /// from the proposed one, and taken where the depth image shows the part at least
  /// jaw_angle_gain (m) narrower across the jaw. 0 = the proposed angle only.
  double jaw_angle_step{M_PI / 12};
  double jaw_angle_gain{0.002};
  /// Jaw: deepest grip below the surface point (m), and the gap kept above what the depth image
  /// shows beside the part (where the fingers land), m.
  double jaw_max_grip_depth{0.02};
  double jaw_min_grip_depth{0.004};
  double jaw_floor_clearance{0.003};
  /// Jaw: when no upright jaw pose is collision-free (a part by a bin wall, where the 120 mm
  /// gripper body reaches the wall), the tool is tilted this far (rad) about the closing axis
  /// through the grip, both ways. The fingers' planes keep their normal, so they meet the part
  /// where the upright jaw would; the fingertips' lower corners go the tilt's share deeper, which
  /// the grip depth leaves room for. 0 = upright only.
  double jaw_max_tilt{0.35};
  /// Operator guidance: with the roi_center input connected, a candidate whose surface point lies
  /// farther than this (m) from the surface point under the ROI pixel is refused — the operator
  /// chose this part, and a point this far off is likely on a neighbour.
  double max_roi_distance{0.03};
  /// ... unless it lies on the touched surface (the perception::SurfaceRegion of the touched
  /// point) and within this distance (m): a 130 mm gearwheel has good points farther off than a
  /// neighbour's.
  double max_roi_surface_distance{0.08};
  /// ... or whose surface point lies more than this (m) deeper or higher than the touched point
  /// (along R's z): a step down to the floor or up onto a neighbour.
  double max_roi_height_step{0.02};
  /// The bin floor's height in R (m; the pick diagram's builder sets it from the cell), NaN =
  /// unknown. A candidate whose surface point lies less than floor_clearance above it is on the
  /// floor beside a part, not on one (a network's peak next to a 4 mm plate can be), and refused.
  double floor_z{NAN};
  double floor_clearance{0.002};
  /// Check the tool against the parts the depth image shows (DepthClearanceChecker) at the
  /// pre-grasp pose and along the approach: the motion planner knows only the table and the bin.
  bool check_scene_clearance{true};
  DepthClearanceOptions scene_clearance;
  /// With roi_center connected, the touched pixel itself is planned as a suction candidate after
  /// the proposed ones (candidate -1, score 0) unless one was proposed within 2 px of it.
  bool touched_point_fallback{true};
  /// Candidates tried per list, and executable plans kept.
  int max_candidates{6};
  int max_plans{4};
  /// Throws std::invalid_argument naming the field and value.
  void Validate() const;
};

/// Turns proposals into executable grasps, as a block:
///
///   candidates (perception::GraspCandidates) ──▶ ┌──────────────┐
///   camera_frame (plants::CameraFrame)        ──▶ │ GraspPlanner │ ──▶ plans (GraspPlans)
///   q (6, rad: the arm now, the IK seed)      ──▶ │              │
///   roi_center (2: u, v px; optional)         ──▶ └──────────────┘
///
/// The gripper policy orders the candidates (suction-only, jaw-only, or both merged by quality:
/// gripper switching); each is solved by GraspPoseSolver (plane fit around the pixel, approach
/// against the surface normal), given a pad size (PadPolicy::kAuto: the largest flat disc) or, for
/// the jaw, the narrowest closing direction near the proposed one (widths measured in the depth
/// image), an opening and a grip depth from the depth beside the part, then IK (collision-free, free yaw
/// for the pad, half-turn symmetry for the jaw) at the pre-grasp pose and a collision-checked
/// straight approach, both also checked against the parts the depth image shows. Candidates on
/// the bin floor, or off the touched part (roi_center: too far and not on the touched surface),
/// are refused; the touched pixel itself is planned last (touched_point_fallback). Refused
/// candidates are listed with the reason. Computed on demand and
/// cached until an input changes: the sequencer evaluates it once per capture. A frame with an
/// empty depth image (a dropped frame) gives kNoFrame, never an exception.
class GraspPlanner final : public systems::LeafSystem {
 public:
  GraspPlanner(std::shared_ptr<const PickMotionPlanner> motion, GraspPlannerConfig config = {});
  const GraspPlannerConfig& config() const { return config_; }
  /// The planning without ports (for tests and tools).
  GraspPlans Plan(const perception::GraspCandidates& candidates, std::shared_ptr<const plants::CameraFrame> frame,
                  const motion::Vector6d& q, std::optional<Eigen::Vector2d> roi_center = std::nullopt) const;

 private:
  struct Option;  // one candidate in policy order
  /// A pad that fits a suction candidate, where (u, v) and the plane there.
  struct PadFit {
    plants::PadSize pad;
    double u, v;
    GraspPoseResult solved;
  };
  void CalcPlans(const systems::Context& context, GraspPlans* plans) const;
  double PadWeight(plants::PadSize pad) const;
  /// The largest pad (kAuto) flat and with its rim on the surface at the candidate or near it.
  std::optional<PadFit> FitPad(const perception::SuctionCandidate& c, const plants::CameraFrame& frame,
                               std::string* why) const;
  std::optional<GraspPlan> PlanSuction(const perception::SuctionCandidate& c, int index, const PadFit& fit,
                                       const plants::CameraFrame& frame, const motion::Vector6d& q,
                                       std::string* why) const;
  std::optional<GraspPlan> PlanJaw(const perception::GraspCandidate& c, int index, const plants::CameraFrame& frame,
                                   const motion::Vector6d& q, std::string* why) const;
  /// PlanJaw's plan for one jaw opening (m).
  std::optional<GraspPlan> PlanJawOpening(const perception::GraspCandidate& c, int index, const GraspPoseResult& solved,
                                          double theta, double opening, const plants::CameraFrame& frame,
                                          const motion::Vector6d& q, std::string* why) const;
  /// How far the IK may turn the tool about its axis: not at all, half a turn (the jaw is
  /// symmetric but for the pad beside it), or any yaw (a pad).
  enum class Yaw { kExact, kHalfTurn, kFree };
  /// IK at the pre-grasp pose, the approach and the scene check; with Yaw::kFree, when the IK's
  /// yaw fails after the IK, the other yaws in turn.
  bool FinishPlan(const motion::Vector6d& q, Yaw yaw, const plants::CameraFrame& frame, GraspPlan* plan,
                  std::string* why) const;
  /// FinishPlan at the plan's yaw (or the IK's choice within `yaw`); `solved`: the IK succeeded.
  bool FinishPlanAtYaw(const motion::Vector6d& q, Yaw yaw, const plants::CameraFrame& frame, GraspPlan* plan,
                       bool* solved, std::string* why) const;
  /// The tool's clearance from the seen scene on the way from q (the arm now) to q_pre, there,
  /// and along the approach (the last `unchecked` metres excluded, where the pad meets the part).
  bool SceneClear(const GraspPlan& plan, const motion::Vector6d& q, const plants::CameraFrame& frame,
                  double unchecked, std::string* why) const;
  int CountRimMisses(const GraspPoseResult& solved, double radius, const plants::CameraFrame& frame) const;
  /// The part's width (m) across the jaw at a solved jaw pose, from the depth image; nullopt when
  /// an edge lies beyond the jaw's reach or the image.
  std::optional<double> MeasureJawWidth(const GraspPoseResult& solved, const plants::CameraFrame& frame) const;

  std::shared_ptr<const PickMotionPlanner> motion_;
  GraspPlannerConfig config_;
  std::shared_ptr<const DepthClearanceChecker> scene_;  ///< null when check_scene_clearance is off
  Eigen::Isometry3d X_TS_{Eigen::Isometry3d::Identity()};  ///< the pad's tip tcp_s in the jaw's tcp
};

}  // namespace tracepick::pick
