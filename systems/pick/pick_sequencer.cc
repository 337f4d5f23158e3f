#include "tracepick/systems/pick/pick_sequencer.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <utility>

#include "tracepick/common/frames.h"
#include "tracepick/systems/tracepen/pen_roi_projector.h"
#include "tracepick/systems/tracepen/pen_types.h"

namespace tracepick::pick {

/// Everything the cycle remembers (abstract state; heavy parts shared, not copied per step).
struct PickSequencer::State {
  PickOutcome outcome;
  double phase_start{0.0};
  double deadline{INFINITY};
  std::int64_t touch_request{0};
  std::int64_t handled_touch{0};
  Eigen::Isometry3d touch_pose{Eigen::Isometry3d::Identity()};
  JointMotionRequest request;
  bool motion_pending{false};  // the last request has not finished yet
  bool view_requested{false};
  bool close_view{false};      // the view being moved to (or captured from) is the close one
  bool close_looked{false};    // the cycle has had its close look
  bool frame_dropped{false};   // the last capture had no depth: the next waits capture_retry_delay
  plants::GripperCommand gripper;
  int attempt{-1};             // index of the plan being tried
  bool lifted_clear{false};    // the running lift needs no joint move up over the rim after it
  bool rise_before_view{false};  // a lift dropped its part before that joint move: it comes first
  double previous_released_at{NAN};  // finish_previous: when the previous part was let go
  // Since when the gripper has reported the part without a break (grip), and has not reported a
  // lifted part (lift, transfer); NaN when not.
  double held_since{NAN};
  double lost_since{NAN};
  PickCause attempt_failure{PickCause::kOk};
  std::string attempt_message;
};

namespace {

void RequireScale(const char* field, double value) {
  if (!(value > 0.0 && value <= 1.0)) {
    throw std::invalid_argument(std::string("PickSequencerConfig: ") + field + " must be in (0, 1], got " +
                                std::to_string(value));
  }
}

void RequirePositive(const char* field, double value) {
  if (!(value > 0.0) || !std::isfinite(value)) {
    throw std::invalid_argument(std::string("PickSequencerConfig: ") + field + " must be positive and finite, got " +
                                std::to_string(value));
  }
}

void RequireNonNegative(const char* field, double value) {
  if (!(value >= 0.0) || !std::isfinite(value)) {
    throw std::invalid_argument(std::string("PickSequencerConfig: ") + field + " must be >= 0 and finite, got " +
                                std::to_string(value));
  }
}

// The first centimetre of a straight lift is not checked against the cell: the pad starts on a
// part lying on the bin floor (the approach's last 5 mm go unchecked for the same reason).
constexpr double kLiftUncheckedStart = 0.01;

std::vector<Eigen::VectorXd> Reversed(std::vector<Eigen::VectorXd> path) {
  std::reverse(path.begin(), path.end());
  return path;
}

// A smaller pad holds less (force ~ area) and peels at a smaller moment (~ force x radius):
// move it gentler (accelerations scale with the square of the speed factor).
double PayloadSpeedFactor(const GraspPlan& plan) {
  if (plan.tool != GraspTool::kSuction) return 1.0;
  switch (plan.pad) {
    case plants::PadSize::kLarge: return 1.0;
    case plants::PadSize::kMedium: return 0.6;
    case plants::PadSize::kSmall: return 0.4;
  }
  return 1.0;
}

enum InputIndex { kTouch, kTracking, kRoi, kJoints, kGripper, kPlans, kMotionStatus };

}  // namespace

void PickSequencerConfig::Validate() const {
  RequirePositive("period", period);
  if (!ready_q.allFinite()) throw std::invalid_argument("PickSequencerConfig: ready_q is not finite");
  if (!place_point_R.allFinite()) throw std::invalid_argument("PickSequencerConfig: place_point_R is not finite");
  RequirePositive("view_height", view_height);
  RequireNonNegative("close_view_height", close_view_height);
  if (close_view_height >= view_height) {
    throw std::invalid_argument("PickSequencerConfig: close_view_height " + std::to_string(close_view_height) +
                                " must be below view_height " + std::to_string(view_height) + " (or 0: no close look)");
  }
  RequirePositive("lift_height", lift_height);
  if (!std::isfinite(min_lift_z)) throw std::invalid_argument("PickSequencerConfig: min_lift_z is not finite");
  RequirePositive("settle_time", settle_time);
  RequirePositive("release_time", release_time);
  RequirePositive("capture_retry_delay", capture_retry_delay);
  RequirePositive("touch_timeout", touch_timeout);
  RequirePositive("motion_timeout_margin", motion_timeout_margin);
  RequirePositive("seal_timeout", seal_timeout);
  RequirePositive("jaw_close_timeout", jaw_close_timeout);
  RequirePositive("jaw_min_width", jaw_min_width);
  RequireNonNegative("jaw_settle_time", jaw_settle_time);
  RequireNonNegative("jaw_loss_time", jaw_loss_time);
  RequireNonNegative("touch_ahead_rise", touch_ahead_rise);
  if (max_attempts < 1) throw std::invalid_argument("PickSequencerConfig: max_attempts must be >= 1");
  if (max_touches < 1) throw std::invalid_argument("PickSequencerConfig: max_touches must be >= 1");
  if (max_captures < 1) throw std::invalid_argument("PickSequencerConfig: max_captures must be >= 1");
  if (begin_with_previous_transfer && !touch_ahead) {
    throw std::invalid_argument("PickSequencerConfig: begin_with_previous_transfer needs touch_ahead (only a "
                                "touch-ahead cycle leaves the next one a part to carry away)");
  }
  if (jaw_force_n < 1 || jaw_force_n > 10) {
    throw std::invalid_argument("PickSequencerConfig: jaw_force_n must be in 1-10 N, got " + std::to_string(jaw_force_n));
  }
  if (jaw_speed_mm_s < 2 || jaw_speed_mm_s > 120) {
    throw std::invalid_argument("PickSequencerConfig: jaw_speed_mm_s must be in 2-120, got " +
                                std::to_string(jaw_speed_mm_s));
  }
  RequireScale("approach_speed", approach_speed);
  RequireScale("lift_speed", lift_speed);
  RequireScale("transfer_speed", transfer_speed);
  RequireScale("move_speed", move_speed);
}

PickSequencer::PickSequencer(std::shared_ptr<const PickMotionPlanner> motion, PickSequencerConfig config)
    : motion_(std::move(motion)), config_(std::move(config)) {
  if (!motion_) throw std::invalid_argument("PickSequencer: the motion planner is null");
  config_.Validate();
  DeclareAbstractInputPort("pen_touch", tracepen::PenTouch{});
  DeclareAbstractInputPort("pen_tracking", tracepen::PenTracking{});
  DeclareAbstractInputPort("pen_roi", tracepen::PenRoi{});
  DeclareVectorInputPort(plants::port_names::kJointPosition, 6);
  DeclareAbstractInputPort(plants::port_names::kGripperState, plants::GripperState{});
  DeclareAbstractInputPort("grasp_plans", GraspPlans{});
  DeclareAbstractInputPort("motion_status", JointMotionStatus{});
  state_index_ = DeclareAbstractState(State{});
  DeclareAbstractOutputPort("touch_request", &PickSequencer::CalcTouchRequest, {abstract_state_ticket()});
  DeclareAbstractOutputPort("touch_pose", &PickSequencer::CalcTouchPose, {abstract_state_ticket()});
  DeclareAbstractOutputPort("motion_request", &PickSequencer::CalcMotionRequest, {abstract_state_ticket()});
  DeclareAbstractOutputPort(plants::port_names::kGripperCommand, &PickSequencer::CalcGripperCommand,
                            {abstract_state_ticket()});
  DeclareAbstractOutputPort("outcome", &PickSequencer::CalcOutcome, {abstract_state_ticket()});
  DeclarePeriodicUnrestrictedUpdateEvent(config_.period, 0.0, &PickSequencer::Update);
}

systems::EventStatus PickSequencer::Update(const systems::Context& context, systems::State* next) const {
  State& s = next->get_mutable_abstract_value<State>(state_index_);
  if (s.outcome.done) return systems::EventStatus::DidNothing();
  Step(context, &s);
  return systems::EventStatus::Succeeded();
}

void PickSequencer::Step(const systems::Context& context, State* s) const {
  const double t = context.get_time();
  const motion::Vector6d q = get_input_port(kJoints).Eval(context);
  const auto& gripper = get_input_port(kGripper).Eval<plants::GripperState>(context);
  const auto& status = get_input_port(kMotionStatus).Eval<JointMotionStatus>(context);
  PickOutcome& out = s->outcome;

  auto enter = [&](PickPhase phase, double timeout) {
    if (out.phase != PickPhase::kStart) out.phases.emplace_back(PickPhaseName(out.phase), t - s->phase_start);
    out.phase = phase;
    s->phase_start = t;
    s->deadline = t + timeout;
  };
  auto finish = [&](bool success, PickCause cause, std::string message) {
    enter(PickPhase::kDone, INFINITY);
    out.done = true;
    out.success = success;
    out.cause = cause;
    out.message = std::move(message);
    out.end_time = t;
    out.attached_part_id = gripper.attached_part_id;
    // Leave the gripper safe: vacuum off.
    s->gripper.activate_module = false;
  };
  auto request_motion = [&](std::vector<Eigen::VectorXd> waypoints, bool dense, double speed) {
    s->request.sequence += 1;
    s->request.waypoints = std::move(waypoints);
    s->request.follow_path = dense;
    s->request.speed_scale = speed;
    s->request.stop = false;
    s->motion_pending = true;
  };
  // Brakes the running followed path to rest (a guarded move whose sensor fired).
  auto request_stop = [&]() {
    s->request.sequence += 1;
    s->request.waypoints.clear();
    s->request.stop = true;
    s->motion_pending = true;
  };
  // Whether the last request has finished; fails the cycle when it was refused.
  auto motion_done = [&]() -> bool {
    if (!s->motion_pending) return true;
    if (status.sequence != s->request.sequence) return false;
    if (status.state == JointMotionStatus::State::kRejected) {
      finish(false, PickCause::kMotionRejected, "the trajectory generator refused motion " +
                                                    std::to_string(status.sequence) + ": " + status.message);
      return false;
    }
    if (status.state == JointMotionStatus::State::kMoving) {
      s->deadline = std::max(s->deadline, status.start_time + status.duration + config_.motion_timeout_margin);
      return false;
    }
    s->motion_pending = !status.done();
    return status.done();
  };
  // While waiting for the touch: to the ready pose above the bin, when not there already.
  auto to_ready = [&]() {
    if ((q - config_.ready_q).cwiseAbs().maxCoeff() <= 1e-3) return;
    const JointPath path = motion_->PlanJoint(q, config_.ready_q, s->request.sequence + 1);
    if (path.ok) request_motion(path.waypoints, false, config_.move_speed);
  };
  auto plan = [&]() -> const GraspPlan& { return out.plans->plans[static_cast<size_t>(s->attempt)]; };
  // While a plan's pad is on, moves are checked with that cup (the grasp planner checked it so).
  auto plan_motion = [&]() -> const PickMotionPlanner& {
    return plan().tool == GraspTool::kSuction ? motion_->ForPad(plan().pad) : *motion_;
  };
  auto held = [&]() {
    return plan().tool == GraspTool::kSuction ? gripper.sealed : gripper.object_detected;
  };
  // Whether the gripper has reported the part for at least `duration` without a break.
  auto held_for = [&](double duration) {
    if (!held()) {
      s->held_since = NAN;
      return false;
    }
    if (std::isnan(s->held_since)) s->held_since = t;
    return t - s->held_since >= duration - 1e-9;
  };
  // Whether the gripper has not reported the part for at least `duration`.
  auto lost_for = [&](double duration) {
    if (held()) {
      s->lost_since = NAN;
      return false;
    }
    if (std::isnan(s->lost_since)) s->lost_since = t;
    return t - s->lost_since >= duration - 1e-9;
  };
  // The plan's jaw opening in the gripper's whole millimetres (table 4.2: 0-40 mm).
  auto jaw_opening_mm = [&] { return std::clamp(static_cast<int>(std::ceil(plan().jaw_opening_m * 1000.0)), 0, 40); };
  // Vacuum off and the jaw open: whatever the gripper held is let go.
  auto let_go = [&] {
    s->gripper.activate_module = false;
    s->gripper.distance_mm = jaw_opening_mm();
  };
  // The joints that put the plan's TCP lift_height (at least to min_lift_z) straight above where
  // it is, over the bin's rim: the target of a joint-space move up.
  auto rise_over_rim = [&]() -> FrameIk {
    Eigen::Isometry3d X_up = motion_->CalcFramePose(plan().tcp_frame(), q);
    X_up.translation().z() = std::max(X_up.translation().z() + config_.lift_height, config_.min_lift_z);
    return plan_motion().Solve(plan().tcp_frame(), X_up, q);
  };
  // Try plan i: gripper set for it, joint path to its pre-grasp pose.
  auto start_attempt = [&](int i) -> bool {
    while (out.plans && i < static_cast<int>(out.plans->plans.size()) && out.attempts < config_.max_attempts) {
      s->attempt = i;
      out.attempts += 1;
      out.plan = plan();
      s->gripper = plants::GripperCommand{};
      if (plan().tool == GraspTool::kSuction) {
        s->gripper.pad = plan().pad;
        s->gripper.distance_mm = 0;  // fingers together: the smallest footprint beside the pad
      } else {
        s->gripper.outside_grip = true;
        s->gripper.distance_mm = jaw_opening_mm();
        s->gripper.speed_mm_s = config_.jaw_speed_mm_s;
        s->gripper.force_n = config_.jaw_force_n;
      }
      // Down onto the pre-grasp pose from above it (GraspPlan::q_above), not sideways.
      JointPath path = plan_motion().PlanJoint(q, plan().q_above, s->request.sequence + 1);
      if (path.ok && plan().q_above != plan().q_pre) path.waypoints.push_back(plan().q_pre);
      if (path.ok) {
        request_motion(path.waypoints, false, config_.move_speed);
        enter(PickPhase::kMoveToPreGrasp, 30.0);
        return true;
      }
      s->attempt_failure = PickCause::kNoReachableGrasp;
      s->attempt_message = "no path to the pre-grasp pose: " + path.reason;
      ++i;
    }
    return false;
  };
  // Once per cycle, where the capture's plans came to nothing: remember why (the cycle's outcome
  // if the close look cannot be had) and move the camera down to close_view_height.
  auto close_look = [&](PickCause cause, std::string message) -> bool {
    if (!(config_.close_view_height > 0.0) || s->close_looked || out.attempts >= config_.max_attempts) return false;
    s->attempt_failure = cause;
    s->attempt_message = std::move(message);
    s->close_looked = true;
    s->close_view = true;
    s->view_requested = false;
    enter(PickPhase::kMoveToView, 30.0);
    return true;
  };
  auto attempt_failed = [&](PickCause cause, std::string message) {
    s->attempt_failure = cause;
    s->attempt_message = std::move(message);
    let_go();
    request_motion(Reversed(plan().approach), true, config_.approach_speed);
    enter(PickPhase::kRetreat, 30.0);
  };

  if (out.phase == PickPhase::kWaitTouch && t > s->deadline) {
    const auto& tracking = get_input_port(kTracking).Eval<tracepen::PenTracking>(context);
    finish(false, PickCause::kPenTimeout, "no touch within " + std::to_string(config_.touch_timeout) + " s (" +
                                              tracking.reason + ")");
    return;
  }
  if (out.phase != PickPhase::kStart && t > s->deadline) {
    finish(false, PickCause::kTimeout,
           std::string("the ") + PickPhaseName(out.phase) + " phase ran past its deadline");
    return;
  }

  switch (out.phase) {
    case PickPhase::kStart: {
      out.start_time = t;
      s->touch_request = 1;
      out.touches = 1;
      if (config_.begin_with_previous_transfer) {
        // The previous cycle's part, lifted clear of the bin, goes to the place pose first.
        const FrameIk place = motion_->Solve("tcp_s", LookingDown(config_.place_point_R), q, true);
        const JointPath path = place.ok ? motion_->PlanJoint(q, place.q, s->request.sequence + 1) : JointPath{};
        if (!path.ok) {
          finish(false, PickCause::kPlaceUnreachable,
                 "the previous part's place pose: " + (place.ok ? path.reason : place.reason));
          return;
        }
        request_motion(path.waypoints, false, config_.transfer_speed);
        enter(PickPhase::kFinishPrevious, 30.0);
        return;
      }
      enter(PickPhase::kWaitTouch, config_.touch_timeout);
      to_ready();
      return;
    }
    case PickPhase::kFinishPrevious: {
      if (std::isnan(s->previous_released_at)) {
        if (!motion_done()) return;
        s->gripper.activate_module = false;  // release, as at the end of a cycle
        s->gripper.distance_mm = 40;
        s->previous_released_at = t;
        return;
      }
      if (t < s->previous_released_at + config_.release_time - 1e-9) return;
      // The touch was requested at the start: its timeout counts from there.
      enter(PickPhase::kWaitTouch, std::max(config_.touch_timeout - (t - out.start_time), 0.0));
      to_ready();
      return;
    }
    case PickPhase::kWaitTouch: {
      motion_done();  // the ready motion may still run
      if (out.done) return;
      const auto& touch = get_input_port(kTouch).Eval<tracepen::PenTouch>(context);
      if (touch.sequence <= s->handled_touch) return;
      s->handled_touch = touch.sequence;
      const auto& tracking = get_input_port(kTracking).Eval<tracepen::PenTracking>(context);
      if (tracking.valid) {
        s->touch_pose = touch.X_PT;
        s->view_requested = false;
        enter(PickPhase::kMoveToView, 30.0);
      } else if (out.touches < config_.max_touches) {
        s->touch_request += 1;
        out.touches += 1;
        s->deadline = t + config_.touch_timeout;
      } else {
        finish(false, PickCause::kPenTrackingLost,
               "no valid tracker pose for " + std::to_string(out.touches) + " touches: " + tracking.reason);
      }
      return;
    }
    case PickPhase::kMoveToView: {
      if (!s->view_requested) {
        if (!motion_done()) return;  // the ready motion (or the dropped lift) first
        if (s->rise_before_view) {
          // Up over the rim before the joint move to the view pose: from low in the bin that
          // move's arc sweeps the open fingers through the pile and along the bin wall.
          s->rise_before_view = false;
          const FrameIk up = rise_over_rim();
          if (up.ok) {
            request_motion({up.q}, false, config_.lift_speed);
            return;
          }
        }
        // pen_roi reflects touch_pose from the previous update on.
        const auto& roi = get_input_port(kRoi).Eval<tracepen::PenRoi>(context);
        out.pen_point_R = roi.p_R;
        const double height = s->close_view ? config_.close_view_height : config_.view_height;
        const Eigen::Isometry3d X_RC = LookingDown(roi.p_R + Eigen::Vector3d(0.0, 0.0, height));
        const FrameIk view = motion_->Solve("tcp_c", X_RC, q, /*free_yaw=*/true);
        const JointPath path = view.ok ? motion_->PlanJoint(q, view.q, s->request.sequence + 1) : JointPath{};
        if (!path.ok) {
          const std::string why = view.ok ? "path to the view pose: " + path.reason
                                          : "camera pose above the touched point: " + view.reason;
          if (s->close_view) {  // the first look's failure stands
            finish(false, s->attempt_failure, s->attempt_message + "; no close look: " + why);
          } else {
            finish(false, PickCause::kViewUnreachable, why);
          }
          return;
        }
        request_motion(path.waypoints, false, config_.move_speed);
        s->view_requested = true;
        return;
      }
      if (motion_done()) enter(PickPhase::kSettle, config_.settle_time + 1.0);
      return;
    }
    case PickPhase::kSettle:
      if (t >= s->phase_start + config_.settle_time - 1e-9) enter(PickPhase::kCapture, 10.0);
      return;
    case PickPhase::kCapture: {
      if (s->frame_dropped && t < s->phase_start + config_.capture_retry_delay - 1e-9) return;
      s->frame_dropped = false;
      const auto& roi = get_input_port(kRoi).Eval<tracepen::PenRoi>(context);
      out.pen_pixel = roi.uv;
      if (!roi.in_view) {
        finish(false, PickCause::kPenOutOfView, "the touched point is not in the image at the view pose");
        return;
      }
      out.captures += 1;
      auto plans = std::make_shared<const GraspPlans>(get_input_port(kPlans).Eval<GraspPlans>(context));
      out.plans = plans;
      switch (plans->status) {
        case GraspPlans::Status::kNoFrame:
          if (out.captures < config_.max_captures) {
            s->phase_start = t;  // retry after the delay
            s->frame_dropped = true;
          } else {
            finish(false, PickCause::kCameraFrameDropped,
                   "no depth in " + std::to_string(out.captures) + " captures: " + plans->message);
          }
          return;
        case GraspPlans::Status::kNoCandidates:
        case GraspPlans::Status::kNoFeasible: {
          const PickCause cause = plans->status == GraspPlans::Status::kNoCandidates ? PickCause::kNoCandidate
                                                                                      : PickCause::kNoReachableGrasp;
          if (s->close_view) {  // the first look's failure stands
            finish(false, s->attempt_failure, s->attempt_message + "; at the close look: " + plans->message);
          } else if (!close_look(cause, plans->message)) {
            finish(false, cause, plans->message);
          }
          return;
        }
        case GraspPlans::Status::kOk: break;
      }
      if (!start_attempt(0) && !close_look(s->attempt_failure, s->attempt_message)) {
        finish(false, s->attempt_failure, s->attempt_message);
      }
      return;
    }
    case PickPhase::kMoveToPreGrasp:
      if (!motion_done()) return;
      if (plan().tool == GraspTool::kSuction) s->gripper.activate_module = true;  // seals on contact
      request_motion(plan().approach, true, config_.approach_speed);
      enter(PickPhase::kApproach, 30.0);
      return;
    case PickPhase::kApproach:
      // A guarded approach: once the pad seals, pressing on to the planned end (it lies a depth
      // error below the surface the camera saw) only pushes and drags the part; brake.
      if (plan().tool == GraspTool::kSuction && gripper.sealed && !s->request.stop) {
        request_stop();
        return;
      }
      if (!motion_done()) return;
      if (plan().tool == GraspTool::kJaw) {
        s->gripper.distance_mm = 0;  // close onto the part, force-limited
        enter(PickPhase::kGrip, config_.jaw_close_timeout + 1.0);
      } else {
        enter(PickPhase::kGrip, config_.seal_timeout + 1.0);
      }
      return;
    case PickPhase::kGrip: {
      const bool suction = plan().tool == GraspTool::kSuction;
      const double waited = t - s->phase_start;
      if (held_for(suction ? 0.0 : config_.jaw_settle_time)) {
        out.grip_point_R = motion_->CalcFramePose(plan().tcp_frame(), q).translation();
        out.attached_part_id = gripper.attached_part_id;
        // A jaw backs out the way it came in, then a joint move takes it up over the rim (below).
        // A pad lifts straight up: backing out along a tilted approach pushed the part into what
        // it leaned on (a plate on the bin wall, a housing on its neighbour) until the seal peeled
        // (lift drops 16 -> 9 in 100 trials), and the joint move's arc dragged a held gearwheel's
        // edge along the bin wall until it peeled (2 of 100): the line goes all the way up where
        // it can. Where it cannot, it rises by the approach's length before the joint move; where
        // the robot would hit the cell on the way up, it backs out.
        std::vector<Eigen::VectorXd> out_path = Reversed(plan().approach);
        bool clear = false;
        if (suction) {
          const motion::Vector6d q_rest = status.rest_position.size() == 6 ? motion::Vector6d(status.rest_position) : q;
          const Eigen::Isometry3d X_end = motion_->CalcFramePose(plan().tcp_frame(), q_rest);
          const double rise = (plan().X_RT_pre.translation() - plan().X_RT.translation()).norm();
          Eigen::Isometry3d X_top = X_end, X_up = X_end;
          X_top.translation().z() = std::max(X_end.translation().z() + rise + config_.lift_height, config_.min_lift_z);
          X_up.translation().z() += rise;
          // Its start touches the part's support (the bin floor), unchecked; the rest must be free.
          for (const Eigen::Isometry3d* X_b : {&X_top, &X_up}) {
            const JointPath line =
                plan_motion().PlanLine(plan().tcp_frame(), X_end, *X_b, q_rest, true, 0.0, kLiftUncheckedStart);
            if (!line.ok) continue;
            out_path = line.waypoints;
            clear = X_b == &X_top;
            break;
          }
        }
        request_motion(out_path, true, config_.lift_speed * PayloadSpeedFactor(plan()));
        s->lifted_clear = clear;
        enter(PickPhase::kLift, 30.0);
        return;
      }
      if (held()) return;  // settling
      if (suction && waited >= config_.seal_timeout) {
        attempt_failed(PickCause::kNoSeal, "the vacuum did not seal within " + std::to_string(config_.seal_timeout) + " s");
      } else if (!suction && (waited >= config_.jaw_close_timeout ||
                              (waited > 0.05 && gripper.jaw_width_m < config_.jaw_min_width))) {
        attempt_failed(PickCause::kJawMissed, "the jaw closed on nothing");
      }
      return;
    }
    case PickPhase::kRetreat:
      if (!motion_done()) return;
      if (!start_attempt(s->attempt + 1) && !close_look(s->attempt_failure, s->attempt_message)) {
        finish(false, s->attempt_failure, s->attempt_message);
      }
      return;
    case PickPhase::kLift:
    case PickPhase::kTransfer: {
      const bool lifting = out.phase == PickPhase::kLift;
      if (lost_for(plan().tool == GraspTool::kSuction ? 0.0 : config_.jaw_loss_time)) {
        if (lifting && config_.recapture_after_drop && !out.next_touch_time && out.attempts < config_.max_attempts &&
            out.captures < config_.max_captures) {
          // Let go, finish the lift (the move to the view pose waits for it) and look again.
          s->attempt_failure = PickCause::kDroppedInLift;
          s->attempt_message = "the gripper lost the part while lifting";
          let_go();
          s->view_requested = false;
          s->close_view = false;  // the part fell: look from the usual height
          s->rise_before_view = !s->lifted_clear;
          s->lost_since = NAN;  // the next lift's loss timer starts afresh
          enter(PickPhase::kMoveToView, 30.0);
          return;
        }
        finish(false, lifting ? PickCause::kDroppedInLift : PickCause::kDroppedInTransfer,
               std::string("the gripper lost the part while ") + (lifting ? "lifting" : "moving to the place pose"));
        return;
      }
      if (lifting && config_.touch_ahead && config_.touch_ahead_rise > 0.0 && !out.next_touch_time &&
          out.grip_point_R &&
          motion_->CalcFramePose(plan().tcp_frame(), q).translation().z() - out.grip_point_R->z() >=
              config_.touch_ahead_rise) {
        out.next_touch_time = t;  // the part is out of the bin: the operator may touch the next one
      }
      if (!motion_done()) return;
      if (lifting && !s->lifted_clear) {
        // Then a joint move to lift_height above, over the bin's rim (timed point-to-point, much
        // faster than following dense line samples; the part is clear of the others now).
        s->lifted_clear = true;
        const FrameIk up = rise_over_rim();
        if (up.ok) {
          request_motion({up.q}, false, config_.lift_speed * PayloadSpeedFactor(plan()));
          return;
        }
      }
      if (lifting) {
        const FrameIk place = plan_motion().Solve(plan().tcp_frame(), LookingDown(config_.place_point_R), q, true);
        if (!place.ok) {
          finish(false, PickCause::kPlaceUnreachable, "place pose: " + place.reason);
          return;
        }
        const JointPath path = plan_motion().PlanJoint(q, place.q, s->request.sequence + 1);
        if (!path.ok) {
          finish(false, PickCause::kPlaceUnreachable, "path to the place pose: " + path.reason);
          return;
        }
        request_motion(path.waypoints, false, config_.transfer_speed * PayloadSpeedFactor(plan()));
        enter(PickPhase::kTransfer, 30.0);
        // Clear of the bin: the operator may touch the next part now.
        if (config_.touch_ahead && !out.next_touch_time) out.next_touch_time = t;
      } else {
        s->gripper.activate_module = false;
        s->gripper.distance_mm = 40;
        enter(PickPhase::kRelease, config_.release_time + 1.0);
      }
      return;
    }
    case PickPhase::kRelease:
      if (t >= s->phase_start + config_.release_time - 1e-9) finish(true, PickCause::kOk, "picked and placed");
      return;
    case PickPhase::kDone:
      return;
  }
}

void PickSequencer::CalcTouchRequest(const systems::Context& context, std::int64_t* request) const {
  *request = context.get_abstract_state<State>(state_index_).touch_request;
}
void PickSequencer::CalcTouchPose(const systems::Context& context, Eigen::Isometry3d* pose) const {
  *pose = context.get_abstract_state<State>(state_index_).touch_pose;
}
void PickSequencer::CalcMotionRequest(const systems::Context& context, JointMotionRequest* request) const {
  *request = context.get_abstract_state<State>(state_index_).request;
}
void PickSequencer::CalcGripperCommand(const systems::Context& context, plants::GripperCommand* command) const {
  *command = context.get_abstract_state<State>(state_index_).gripper;
}
void PickSequencer::CalcOutcome(const systems::Context& context, PickOutcome* outcome) const {
  *outcome = context.get_abstract_state<State>(state_index_).outcome;
}

}  // namespace tracepick::pick
