#include "tracepick/systems/pick/trajectory_block.h"

#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <string>

#include "tracepick/systems/motion/trajectory/trajectory_planner.h"

namespace tracepick::pick {

using systems::Context;
using systems::State;

const char* to_string(JointMotionStatus::State state) {
  switch (state) {
    case JointMotionStatus::State::kIdle: return "idle";
    case JointMotionStatus::State::kMoving: return "moving";
    case JointMotionStatus::State::kDone: return "done";
    case JointMotionStatus::State::kRejected: return "rejected";
  }
  return "unknown";
}

namespace {

// A followed path's first sample this close (rad, joint-space chord; <= 2.6 mm at the UR10's
// reach) to the reference is the reference.
constexpr double kPathJoinDistance = 2e-3;

std::string Number(double value) {
  char buffer[32];
  std::snprintf(buffer, sizeof(buffer), "%.9g", value);
  return buffer;
}

}  // namespace

TrajectoryBlock::TrajectoryBlock(motion::KinematicLimits limits, const Eigen::VectorXd& q_initial, double period,
                                 Eigen::VectorXd lower, Eigen::VectorXd upper)
    : limits_(std::move(limits)), q_initial_(q_initial), period_(period), lower_(std::move(lower)),
      upper_(std::move(upper)) {
  limits_.Validate();
  const int n = limits_.num_joints();
  if (q_initial_.size() != n || !q_initial_.allFinite()) {
    throw std::logic_error("TrajectoryBlock: q_initial must have " + std::to_string(n) +
                           " finite entries (one per joint of the limits)");
  }
  if (!(period > 0.0) || !std::isfinite(period)) {
    throw std::logic_error("TrajectoryBlock: the period must be positive and finite, got " + Number(period));
  }
  if (lower_.size() != upper_.size() || (lower_.size() != 0 && lower_.size() != n)) {
    throw std::logic_error("TrajectoryBlock: position limits must be empty or have " + std::to_string(n) +
                           " entries each");
  }
  for (Eigen::Index i = 0; i < lower_.size(); ++i) {
    if (!(lower_[i] <= upper_[i])) {
      throw std::logic_error("TrajectoryBlock: joint " + std::to_string(i) + " has lower limit " + Number(lower_[i]) +
                             " above upper limit " + Number(upper_[i]));
    }
  }
  DeclareAbstractInputPort("request", JointMotionRequest{}, systems::InputPortOptions{false});
  motion_index_ = DeclareAbstractState(ActiveMotion{JointMotionStatus{}, motion::JointTrajectory(), std::nullopt, 0.0, q_initial_});
  DeclareVectorOutputPort("q_ref", n, &TrajectoryBlock::CalcPosition, {time_ticket(), abstract_state_ticket()});
  DeclareVectorOutputPort("v_ref", n, &TrajectoryBlock::CalcVelocity, {time_ticket(), abstract_state_ticket()});
  DeclareAbstractOutputPort("status", &TrajectoryBlock::CalcStatus, {time_ticket(), abstract_state_ticket()});
  DeclarePeriodicUnrestrictedUpdateEvent(period, 0.0, &TrajectoryBlock::Update);
}

std::string TrajectoryBlock::Validate(const JointMotionRequest& request) const {
  if (request.waypoints.empty()) return "the request has no waypoints";
  for (size_t k = 0; k < request.waypoints.size(); ++k) {
    const Eigen::VectorXd& q = request.waypoints[k];
    const std::string where = "waypoint " + std::to_string(k);
    if (q.size() != num_joints()) {
      return where + " has " + std::to_string(q.size()) + " entries, expected " + std::to_string(num_joints());
    }
    for (Eigen::Index i = 0; i < q.size(); ++i) {
      if (!std::isfinite(q[i])) return where + ", joint " + std::to_string(i) + " is not finite";
      if (lower_.size() > 0 && (q[i] < lower_[i] || q[i] > upper_[i])) {
        return where + ", joint " + std::to_string(i) + " = " + Number(q[i]) + " is outside [" + Number(lower_[i]) +
               ", " + Number(upper_[i]) + "]";
      }
    }
  }
  if (!(request.speed_scale > 0.0 && request.speed_scale <= 1.0)) {
    return "speed_scale " + Number(request.speed_scale) + " is outside (0, 1]";
  }
  if (request.follow_path && request.profile != motion::ProfileType::kTrapezoidal) {
    return "a followed path (follow_path) is timed with a trapezoidal profile only";
  }
  if (request.profile == motion::ProfileType::kJerkLimited && !limits_.has_jerk()) {
    return "a jerk-limited profile was requested but the block has no jerk limits";
  }
  return "";
}

Eigen::VectorXd TrajectoryBlock::ReferenceAt(const ActiveMotion& motion, double time) const {
  if (!motion.has_motion()) return motion.hold;
  return motion.StateAt(time).position;
}

void TrajectoryBlock::Update(const Context& context, State* next) const {
  const auto* request = get_input_port(0).HasValue(context) ? &get_input_port(0).Eval<JointMotionRequest>(context)
                                                             : nullptr;
  ActiveMotion& motion = next->get_mutable_abstract_value<ActiveMotion>(motion_index_);
  const double now = context.get_time();
  const bool running = motion.RunningAt(now);
  if (motion.status.state == JointMotionStatus::State::kMoving && !running) {
    motion.status.state = JointMotionStatus::State::kDone;
  }
  if (request == nullptr || request->sequence == 0 || request->sequence == motion.status.sequence) return;

  if (request->stop) {
    motion.status.sequence = request->sequence;
    motion.status.message.clear();
    if (running && motion.path) {
      // A guarded stop brakes at the arm's limits, not at the gentle approach's scaled ones
      // (those stopped a sealed pad 1.7 mm further on, pressing the part into the floor).
      const Eigen::MatrixXd& points = motion.path->waypoints();
      std::vector<Eigen::VectorXd> waypoints;
      for (Eigen::Index k = 0; k < points.cols(); ++k) waypoints.emplace_back(points.col(k));
      const double full = motion::PathTrajectory(waypoints, limits_).max_path_acceleration();
      motion.path = motion.path->BrakedAt(now - motion.start_time, full);
      motion.status.state = motion.RunningAt(now) ? JointMotionStatus::State::kMoving : JointMotionStatus::State::kDone;
      motion.status.start_time = motion.start_time;
      motion.status.duration = motion.duration();
    } else if (running) {
      motion.status.state = JointMotionStatus::State::kRejected;
      motion.status.message = "stop: motion " + std::to_string(motion.status.sequence) +
                              " is point-to-point; only a followed path is braked";
      motion.status.duration = 0.0;
    } else {
      motion.status.state = JointMotionStatus::State::kDone;
      motion.status.start_time = now;
      motion.status.duration = 0.0;
    }
    return;
  }
  if (running) {
    // Keep following the running motion; only report that this request was not taken.
    motion.status.message = "motion " + std::to_string(motion.status.sequence) + " is still running";
    motion.status.sequence = request->sequence;
    motion.status.state = JointMotionStatus::State::kRejected;
    motion.status.duration = 0.0;
    return;
  }
  // A new request: plan it from where the reference rests now, or say why not.
  std::string problem = Validate(*request);
  const Eigen::VectorXd start = ReferenceAt(motion, now);
  if (problem.empty()) {
    std::vector<Eigen::VectorXd> waypoints;
    waypoints.reserve(request->waypoints.size() + 1);
    waypoints.push_back(start);
    // A followed path planned from the measured joints starts where the reference rests: a first
    // sample that close to it is that point (the arm lags, or a pressed pad holds it short, by up
    // to a millimetre; a piece that short would make the whole path crawl, PathTrajectory).
    const bool joins = request->follow_path && !request->waypoints.empty() &&
                       (request->waypoints.front() - start).norm() <= kPathJoinDistance;
    waypoints.insert(waypoints.end(), request->waypoints.begin() + (joins ? 1 : 0), request->waypoints.end());
    try {
      motion::KinematicLimits limits = limits_;
      if (request->speed_scale != 1.0) {
        const double s = request->speed_scale;
        limits.max_velocity *= s;
        limits.max_acceleration *= s * s;
        if (limits.has_jerk()) limits.max_jerk *= s * s * s;
      }
      if (request->follow_path) {
        motion.path.emplace(waypoints, limits);
        motion.trajectory = motion::JointTrajectory();
      } else {
        motion.trajectory = motion::PlanPath(waypoints, limits, request->profile, request->synchronization);
        motion.path.reset();
      }
    } catch (const std::logic_error& e) {
      problem = e.what();
    }
  }
  motion.status.sequence = request->sequence;
  if (!problem.empty()) {
    motion.hold = start;
    motion.trajectory = motion::JointTrajectory();
    motion.path.reset();
    motion.status.state = JointMotionStatus::State::kRejected;
    motion.status.message = problem;
    motion.status.duration = 0.0;
    return;
  }
  motion.start_time = now;
  motion.status.state = JointMotionStatus::State::kMoving;
  motion.status.message.clear();
  motion.status.start_time = now;
  motion.status.duration = motion.duration();
}

void TrajectoryBlock::CalcPosition(const Context& context, Eigen::VectorXd* q) const {
  *q = ReferenceAt(context.get_abstract_state<ActiveMotion>(motion_index_), context.get_time());
}

void TrajectoryBlock::CalcVelocity(const Context& context, Eigen::VectorXd* v) const {
  const ActiveMotion& motion = context.get_abstract_state<ActiveMotion>(motion_index_);
  if (!motion.has_motion()) {
    v->setZero();
  } else {
    *v = motion.StateAt(context.get_time()).velocity;
  }
}

void TrajectoryBlock::CalcStatus(const Context& context, JointMotionStatus* status) const {
  const ActiveMotion& motion = context.get_abstract_state<ActiveMotion>(motion_index_);
  *status = motion.status;
  status->rest_position = motion.has_motion() ? motion.StateAt(motion.start_time + motion.duration()).position : motion.hold;
  // Done as soon as the time is past the end, even between two updates.
  if (status->state == JointMotionStatus::State::kMoving &&
      context.get_time() - status->start_time >= status->duration) {
    status->state = JointMotionStatus::State::kDone;
  }
}

}  // namespace tracepick::pick
