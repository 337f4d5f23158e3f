#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <Eigen/Core>

#include "tracepick/systems/pick/grasp_planner.h"

namespace tracepick::pick {

/// How a pick cycle ended: success or one named failure cause. The names (PickCauseName) are the
/// `cause` strings of trials.jsonl.
enum class PickCause {
  kOk,
  kPenTimeout,          ///< no touch came within touch_timeout
  kPenTrackingLost,     ///< touches came, but the tracker had no valid pose for them
  kPenOutOfView,        ///< the touched point is not in the camera image at the view pose
  kViewUnreachable,     ///< no collision-free IK / path to the camera pose above the point
  kCameraFrameDropped,  ///< no depth at the capture, after the retries
  kNoCandidate,         ///< the proposer found nothing the gripper policy may use
  kNoReachableGrasp,    ///< candidates, but none with a pose, IK and free approach
  kNoSeal,              ///< the vacuum never sealed (every attempt)
  kJawMissed,           ///< the jaw closed on nothing (every attempt)
  kDroppedInLift,       ///< the gripper lost the part while lifting
  kDroppedInTransfer,   ///< ... on the way to the place pose
  kPlaceUnreachable,    ///< no IK / path to the place pose
  kMotionRejected,      ///< the trajectory generator refused a request
  kTimeout,             ///< a state ran past its deadline
  // Set by the evaluation (ground truth), not by the sequencer:
  kWrongPart,           ///< a part was placed, but not the one the operator touched
  kNotPlaced,           ///< the sensors said success but no part arrived at the place
  kSimulationError,     ///< the simulation failed (unstable physics, exception)
};

/// "ok", "pen_timeout", "pen_tracking_lost", ... (snake case).
const char* PickCauseName(PickCause cause);
/// All causes in declaration order (for reports and tests).
std::vector<PickCause> AllPickCauses();

/// Phases of the pick cycle (thesis 4.3.1 "action manager").
enum class PickPhase {
  kStart,
  /// (PickSequencerConfig::begin_with_previous_transfer) the touch is requested while the arm
  /// carries the previous cycle's part to the place pose and releases it
  kFinishPrevious,
  kWaitTouch,     ///< touch requested; the arm moves to the ready pose meanwhile
  kMoveToView,    ///< camera to the pre-grasp view above the touched point
  kSettle,        ///< let the arm come to rest before the capture
  kCapture,       ///< take the frame, propose, plan
  kMoveToPreGrasp,
  kApproach,
  kGrip,          ///< vacuum seal / jaw closing
  kRetreat,       ///< back out of a failed grip
  kLift,
  kTransfer,
  kRelease,
  kDone,
};
const char* PickPhaseName(PickPhase phase);

/// What the sequencer reports: the outcome once done, and the cycle's record so far.
struct PickOutcome {
  bool done{false};
  bool success{false};
  PickCause cause{PickCause::kOk};
  std::string message;
  PickPhase phase{PickPhase::kStart};
  double start_time{0.0};
  double end_time{0.0};
  int attempts{0};
  int touches{0};
  int captures{0};
  std::optional<Eigen::Vector3d> pen_point_R;   ///< the touched point (tracker, in R)
  std::optional<Eigen::Vector2d> pen_pixel;     ///< ... in the capture
  std::optional<GraspPlan> plan;                ///< the plan of the last attempt
  std::optional<Eigen::Vector3d> grip_point_R;  ///< TCP position (FK) when the grip closed
  std::int32_t attached_part_id{0};             ///< sim: what the gripper reported holding
  std::shared_ptr<const GraspPlans> plans;      ///< the capture's plans (frame included)
  std::vector<std::pair<std::string, double>> phases;  ///< time per phase, in order
  /// With PickSequencerConfig::touch_ahead: when the held part cleared the bin and the next
  /// touch could be asked for (unset when no part got that far).
  std::optional<double> next_touch_time;
  /// The cycle's share of the cell's time: from its touch request to the next one — the end of
  /// the cycle, or with touch_ahead the moment its part cleared the bin (its transfer and
  /// release then overlap the next cycle's touch).
  double cycle_time() const { return (next_touch_time ? *next_touch_time : end_time) - start_time; }
};

}  // namespace tracepick::pick
