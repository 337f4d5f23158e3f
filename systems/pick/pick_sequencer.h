#pragma once

#include <cstdint>
#include <memory>
#include <string>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "tracepick/plants/plant_ports.h"
#include "tracepick/systems/framework/leaf_system.h"
#include "tracepick/systems/pick/grasp_planner.h"
#include "tracepick/systems/pick/joint_motion_request.h"
#include "tracepick/systems/pick/pick_motion_planner.h"
#include "tracepick/systems/pick/pick_outcome.h"

namespace tracepick::pick {

struct PickSequencerConfig {
  double period{0.002};  ///< s, update period (the plant's control period)
  /// Where the arm waits for the touch (joints; the builder puts the camera above the bin).
  motion::Vector6d ready_q{motion::Vector6d::Zero()};
  /// The TCP (of the tool used) at the release, tool pointing down; the part drops from here.
  Eigen::Vector3d place_point_R{0.3, 0.6, 0.15};
  double view_height{0.45};   ///< m, camera above the touched point at the capture
  /// A closer second look (m above the touched point; 0 = none) when the capture's candidates
  /// gave no executable plan, or every plan failed its grip with attempts left: once per
  /// cycle, the camera moves down to it, captures and plans again. A small part's face spans
  /// few pixels at view_height (a standing motor's 28 mm flange ~23 px at 0.45 m), and the depth
  /// camera loses 2-3 px at every edge; closer, pixels are smaller and the noise (~ z^2) lower.
  /// Must lie below view_height and above the camera's minimum range over the part.
  double close_view_height{0.0};
  double lift_height{0.15};   ///< m, straight up from the grip ...
  /// ... and at least up to this TCP height (m, in R), so a held part clears the bin walls before
  /// the transfer (the builder sets the bin rim + a part's height).
  double min_lift_z{0.0};
  double settle_time{0.1};    ///< s at the view pose before the capture
  double release_time{0.3};   ///< s for the part to leave the gripper
  int max_attempts{3};        ///< grasp attempts (next plan after a failed grip)
  int max_touches{3};         ///< touch requests when the tracking is lost
  int max_captures{3};        ///< captures when the frame is dropped (or after a drop, below)
  /// A part lost while lifting falls back near where it lay: let go, finish the lift (rising over
  /// the rim first when the lift had not cleared the bin), return to the view pose, capture and
  /// plan again (while attempts and captures remain) instead of ending the cycle.
  bool recapture_after_drop{true};
  /// The operator touches the next part while the robot carries this one away: the cell asks
  /// for the next touch as soon as the held part is out of the bin (touch_ahead_rise), and the
  /// cycle's time ends there (PickOutcome::next_touch_time). The operator's hand enters the bin
  /// only after the part and the gripper have left it.
  bool touch_ahead{false};
  /// With touch_ahead: how far (m) the TCP must have risen above where it gripped before the next
  /// touch is asked for. The held part's lowest point lay at or above the bin floor, so after
  /// the bin's depth (+ a margin) it is out of the bin; the builder sets that. 0: once the lift
  /// ends. A part lost after the request is not looked for again (the operator is in the bin).
  double touch_ahead_rise{0.0};
  /// A cycle as it runs after a touch-ahead cycle: it begins with the arm over the bin holding
  /// the previous part, carries it to the place pose and releases it (phase finish_previous)
  /// while its touch is already requested, then waits at the ready pose. For one-cycle
  /// simulations in steady state (each trial starts where the previous one asked for its
  /// touch); the gripper holds nothing. Needs touch_ahead.
  bool begin_with_previous_transfer{false};
  double capture_retry_delay{0.1};  ///< s between captures
  double touch_timeout{15.0};       ///< s from a touch request to its touch
  double motion_timeout_margin{2.0};  ///< s beyond a motion's planned duration
  double seal_timeout{0.4};         ///< s after the approach for the vacuum to seal
  double jaw_close_timeout{1.5};    ///< s for the jaw to close on the part
  double jaw_min_width{0.002};      ///< m: a jaw closed below this holds nothing
  /// s the jaw must report the part continuously before the lift: its object detection (fingers
  /// stalled on the part at full force) comes and goes while the closing fingers still push the
  /// part into place; lifting at the first report lifted a part that was still sliding.
  double jaw_settle_time{0.05};
  /// s without the jaw's object detection before a lifted or carried part counts as dropped
  /// (a single step's flicker of a held part is not a drop; a dropped part never comes back).
  double jaw_loss_time{0.02};
  int jaw_force_n{10};              ///< 1-10 N (table 4.2)
  int jaw_speed_mm_s{120};          ///< 2-120 mm/s
  /// Speed scales (0, 1] of the motions: approach and retreat, lift, transfer, other moves.
  /// Lift and transfer with the M / S pad run at a further 0.6 / 0.4 of theirs (smaller pads
  /// hold less and peel sooner). The lift and the transfer run at the arm's limits: in 100
  /// trials, 0.4 and 0.5 of them dropped no fewer parts (9 + 1 against 10 + 0) and took 2.1 s
  /// longer per cycle; the pads hold the inertia, what peels them is a part caught by another.
  double approach_speed{0.4};
  double lift_speed{1.0};
  double transfer_speed{1.0};
  double move_speed{1.0};
  /// Throws std::invalid_argument naming the field and value.
  void Validate() const;
};

/// The pick cycle as an explicit state machine (the thesis's "action manager", 4.3.1):
///
///   pen_touch (tracepen::PenTouch)           ──▶ ┌───────────────┐ ──▶ touch_request (std::int64_t)
///   pen_tracking (tracepen::PenTracking)     ──▶ │               │ ──▶ touch_pose (Eigen::Isometry3d)
///   pen_roi (tracepen::PenRoi)               ──▶ │ PickSequencer │ ──▶ motion_request (JointMotionRequest)
///   joint_position (6, rad)                  ──▶ │               │ ──▶ gripper_command (GripperCommand)
///   gripper_state (plants::GripperState)     ──▶ │               │ ──▶ outcome (PickOutcome)
///   grasp_plans (GraspPlans)                 ──▶ │               │
///   motion_status (JointMotionStatus)        ──▶ └───────────────┘
///
/// [begin_with_previous_transfer: the previous part to the place pose and released, the touch
/// already requested] -> request a touch (moving to the ready pose meanwhile) -> camera to view_height above the touched
/// point -> settle -> capture: evaluate grasp_plans once (proposer + planner on this frame; where
/// none is executable, or all failed their grip, once more from close_view_height) -> per
/// plan: pre-grasp (collision-free joint path), straight approach, grip (vacuum seal / jaw closes on
/// the part), lift straight up, transfer to the place pose, release. Failures: tracking lost ->
/// another touch; dropped frame -> another capture; no seal / jaw on nothing -> retreat along the
/// approach and try the next plan (up to max_attempts); part lost while lifting -> rise over the
/// rim, look again from the view pose and plan anew (recapture_after_drop), or in transfer -> failure (gripper
/// sensors). Every state has a deadline, so a cycle always ends, with exactly
/// one PickCause.
///
/// The outputs depend on the state only (no feedthrough): an unrestricted update every `period`
/// reads the inputs. touch_pose is the tracker pose latched at the touch (wire it to the ROI
/// projector). Motion planning (IK for tcp_c/tcp_s/tcp, straight lines, joint paths) comes from
/// the shared PickMotionPlanner. With touch_ahead the cycle's time ends when the held part
/// clears the bin, where the next touch can be asked for (PickOutcome::cycle_time).
class PickSequencer final : public systems::LeafSystem {
 public:
  struct State;
  PickSequencer(std::shared_ptr<const PickMotionPlanner> motion, PickSequencerConfig config);
  const PickSequencerConfig& config() const { return config_; }

 private:
  systems::EventStatus Update(const systems::Context& context, systems::State* next) const;
  void Step(const systems::Context& context, State* s) const;
  void CalcTouchRequest(const systems::Context& context, std::int64_t* request) const;
  void CalcTouchPose(const systems::Context& context, Eigen::Isometry3d* pose) const;
  void CalcMotionRequest(const systems::Context& context, JointMotionRequest* request) const;
  void CalcGripperCommand(const systems::Context& context, plants::GripperCommand* command) const;
  void CalcOutcome(const systems::Context& context, PickOutcome* outcome) const;

  std::shared_ptr<const PickMotionPlanner> motion_;
  PickSequencerConfig config_;
  int state_index_{-1};
};

}  // namespace tracepick::pick
