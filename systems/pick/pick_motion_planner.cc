#include "tracepick/systems/pick/pick_motion_planner.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <mutex>
#include <stdexcept>
#include <utility>

#include "tracepick/systems/pick/mounted_pad_model.h"

namespace tracepick::pick {

struct PickMotionPlanner::Shared {
  explicit Shared(motion::CollisionChecker c) : checker(std::move(c)) {}
  std::mutex mutex;  // guards checker and frames
  motion::CollisionChecker checker;
  std::map<std::string, Eigen::Isometry3d> frames;

  Eigen::VectorXd WithFingers(const Eigen::VectorXd& q6, double fingers) const {
    Eigen::VectorXd q(checker.num_positions());
    q.head(6) = q6;
    q.tail(q.size() - 6).setConstant(fingers);
    return q;
  }
};

PickMotionPlanner::PickMotionPlanner(motion::RobotModel model, motion::CollisionChecker checker,
                                     PickMotionPlannerOptions options)
    : model_(std::move(model)), options_(std::move(options)), shared_(std::make_unique<Shared>(std::move(checker))) {
  if (!model_.HasLink("tool0")) throw std::invalid_argument("PickMotionPlanner: the robot model has no link tool0");
  if (options_.limits.size() != 6) {
    throw std::invalid_argument("PickMotionPlanner: joint limits '" + options_.limits.name() + "' have " +
                                std::to_string(options_.limits.size()) + " joints, not 6");
  }
  if (shared_->checker.num_positions() < 6) {
    throw std::invalid_argument("PickMotionPlanner: the collision checker has fewer than 6 positions");
  }
  if (options_.free_yaw_samples < 1) throw std::invalid_argument("PickMotionPlanner: free_yaw_samples must be >= 1");
}

PickMotionPlanner::~PickMotionPlanner() = default;

std::shared_ptr<const PickMotionPlanner> PickMotionPlanner::WithCups(
    const motion::RobotModel& model, const std::function<motion::CollisionChecker(const motion::RobotModel&)>& make_cell,
    const PickMotionPlannerOptions& options) {
  auto planner = std::make_shared<PickMotionPlanner>(model, make_cell(model), options);
  for (const plants::PadSize pad : {plants::PadSize::kLarge, plants::PadSize::kMedium, plants::PadSize::kSmall}) {
    const motion::RobotModel mounted = MountedPadModel(model, pad);
    planner->cups_[static_cast<std::size_t>(pad)] = std::make_shared<const PickMotionPlanner>(mounted, make_cell(mounted), options);
  }
  return planner;
}

const PickMotionPlanner& PickMotionPlanner::ForPad(plants::PadSize pad) const {
  const auto& cup = cups_.at(static_cast<std::size_t>(pad));
  return cup ? *cup : *this;
}

Eigen::Isometry3d PickMotionPlanner::FrameInFlange(const std::string& frame) const {
  std::lock_guard<std::mutex> lock(shared_->mutex);
  auto it = shared_->frames.find(frame);
  if (it == shared_->frames.end()) it = shared_->frames.emplace(frame, model_.CalcFixedPose("tool0", frame)).first;
  return it->second;
}

Eigen::Isometry3d PickMotionPlanner::CalcFramePose(const std::string& frame, const motion::Vector6d& q) const {
  return kinematics_.CalcFlangePose(q) * FrameInFlange(frame);
}

bool PickMotionPlanner::IsCollisionFree(const motion::Vector6d& q) const {
  std::lock_guard<std::mutex> lock(shared_->mutex);
  return !shared_->checker.IsInCollision(shared_->WithFingers(q, options_.finger_position));
}

FrameIk PickMotionPlanner::Solve(const std::string& frame, const Eigen::Isometry3d& X_RF, const motion::Vector6d& seed,
                                 bool free_yaw, bool symmetric_yaw) const {
  FrameIk best;
  best.reason = "no IK solution within the joint limits";
  if (!X_RF.matrix().allFinite()) {
    best.reason = "target pose is not finite";
    return best;
  }
  const Eigen::Isometry3d X_EF = FrameInFlange(frame);
  const int yaws = free_yaw ? options_.free_yaw_samples : (symmetric_yaw ? 2 : 1);
  double best_distance = INFINITY;
  int solutions = 0, colliding = 0;
  std::string first_collision;
  for (int k = 0; k < yaws; ++k) {
    const Eigen::Isometry3d X = X_RF * Eigen::AngleAxisd(2.0 * M_PI * k / yaws, Eigen::Vector3d::UnitZ());
    const motion::UrIkResult ik = kinematics_.SolveTool(X, X_EF, seed, options_.limits);
    for (int i = 0; i < ik.size(); ++i) {
      ++solutions;
      const motion::Vector6d& q = ik[i].q;
      const double distance = (q - seed).squaredNorm();
      if (distance >= best_distance) continue;
      if (!IsCollisionFree(q)) {
        if (colliding++ == 0) {
          std::lock_guard<std::mutex> lock(shared_->mutex);
          const motion::CollisionResult hit = shared_->checker.CheckConfiguration(shared_->WithFingers(q, options_.finger_position));
          if (!hit.pairs.empty()) first_collision = hit.pairs.front().body_a + " - " + hit.pairs.front().body_b;
        }
        continue;
      }
      best_distance = distance;
      best.ok = true;
      best.q = q;
      best.X_RF = X;
    }
  }
  if (best.ok) {
    best.reason = "ok";
  } else if (solutions > 0) {
    best.reason = "every IK solution (" + std::to_string(solutions) + ") collides with the cell (nearest the seed: " +
                  first_collision + ")";
  }
  return best;
}

JointPath PickMotionPlanner::PlanLine(const std::string& frame, const Eigen::Isometry3d& X_a,
                                      const Eigen::Isometry3d& X_b, const motion::Vector6d& q_a,
                                      bool check_collisions, double unchecked_end, double unchecked_start) const {
  JointPath path;
  path.dense = true;
  const motion::CartesianLineResult line =
      motion::PlanCartesianLine(kinematics_, FrameInFlange(frame), X_a, X_b, q_a, options_.limits, options_.line);
  if (!line.ok) {
    path.reason = "straight tool line: " + line.reason;
    return path;
  }
  if (check_collisions) {
    const double length = (X_b.translation() - X_a.translation()).norm();
    const double checked_to = length > 0.0 ? std::max(0.0, 1.0 - unchecked_end / length) : 1.0;
    const double checked_from = length > 0.0 ? std::min(1.0, unchecked_start / length) : 0.0;
    const size_t last = line.waypoints.size() - 1;
    const size_t end = std::max<size_t>(1, static_cast<size_t>(std::floor(checked_to * last)) + 1);
    const size_t begin = std::min(end - 1, static_cast<size_t>(std::ceil(checked_from * last)));
    const size_t n = end - begin;
    std::lock_guard<std::mutex> lock(shared_->mutex);
    Eigen::MatrixXd positions(shared_->checker.num_positions(), static_cast<Eigen::Index>(n));
    for (size_t i = 0; i < n; ++i) {
      positions.col(static_cast<Eigen::Index>(i)) = shared_->WithFingers(line.waypoints[begin + i], options_.finger_position);
    }
    const motion::PathCheckResult check = shared_->checker.CheckTrajectory(positions, options_.check_step);
    if (check.in_collision) {
      path.reason = "straight tool line collides: " + check.collision.ToString();
      return path;
    }
  }
  path.ok = true;
  path.reason = "ok";
  path.waypoints = line.waypoints;
  return path;
}

bool PickMotionPlanner::IsStraightMoveFree(const motion::Vector6d& q_a, const motion::Vector6d& q_b,
                                           std::string* why) const {
  std::lock_guard<std::mutex> lock(shared_->mutex);
  Eigen::MatrixXd positions(shared_->checker.num_positions(), 2);
  positions.col(0) = shared_->WithFingers(q_a, options_.finger_position);
  positions.col(1) = shared_->WithFingers(q_b, options_.finger_position);
  const motion::PathCheckResult check = shared_->checker.CheckTrajectory(positions, options_.check_step);
  if (check.in_collision && why) *why = check.collision.ToString();
  return !check.in_collision;
}

JointPath PickMotionPlanner::PlanJoint(const motion::Vector6d& q_a, const motion::Vector6d& q_b,
                                       std::uint64_t seed) const {
  JointPath path;
  motion::CollisionFreePathOptions options = options_.path;
  options.seed = seed;
  motion::CollisionFreePathResult result;
  {
    std::lock_guard<std::mutex> lock(shared_->mutex);
    result = motion::PlanCollisionFreePath(&shared_->checker, shared_->WithFingers(q_a, options_.finger_position),
                                           shared_->WithFingers(q_b, options_.finger_position), options_.limits,
                                           options);
  }
  if (!result.ok) {
    path.reason = "joint path: " + result.reason;
    return path;
  }
  path.ok = true;
  path.reason = result.reason;
  for (const Eigen::VectorXd& q : result.waypoints) path.waypoints.push_back(q.head(6));
  return path;
}

}  // namespace tracepick::pick
