#pragma once

#include <array>
#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "tracepick/plants/plant_ports.h"
#include "tracepick/systems/motion/cartesian/cartesian_line.h"
#include "tracepick/systems/motion/collision/collision_checker.h"
#include "tracepick/systems/motion/kinematics/joint_limits.h"
#include "tracepick/systems/motion/kinematics/robot_model.h"
#include "tracepick/systems/motion/kinematics/ur_kinematics.h"
#include "tracepick/systems/motion/planning/collision_free_path.h"

namespace tracepick::pick {

/// A joint-space answer of the PickMotionPlanner: the configurations to move through (the start
/// included), or why there are none.
struct JointPath {
  bool ok{false};
  std::string reason;                     ///< "ok", or a sentence naming what failed
  std::vector<Eigen::VectorXd> waypoints;  ///< 6 entries each; empty unless ok
  bool dense{false};  ///< a sampled Cartesian line (follow it without stopping), not via points
};

/// One collision-free IK answer for a tool frame.
struct FrameIk {
  bool ok{false};
  std::string reason;
  motion::Vector6d q{motion::Vector6d::Zero()};
  Eigen::Isometry3d X_RF{Eigen::Isometry3d::Identity()};  ///< the pose solved (with the yaw chosen)
};

struct PickMotionPlannerOptions {
  motion::JointLimits limits{motion::JointLimits::Ur10Default()};
  /// Finger joint position (m, each finger; jaw gap = 2x) assumed for collision checks.
  double finger_position{0.02};
  /// Largest geometry motion (m) between two collision checks of a path.
  double check_step{0.005};
  /// Yaw samples about the tool z axis for frames whose yaw is free (suction, camera).
  int free_yaw_samples{12};
  motion::CartesianLineOptions line;
  motion::CollisionFreePathOptions path;
};

/// The motion side of a pick, shared by the grasp planner and the sequencer: collision-free IK for
/// any tool frame of the UR model (tcp, tcp_s, tcp_c), straight tool lines (approach, lift) as
/// dense joint paths, and collision-free joint-space paths (transfer), all checked against the
/// static cell (table, bin) of `checker`.
///
/// Thread-safe and const: one planner serves every Monte-Carlo trial; the FCL checker is mutable,
/// so its queries are serialized by a mutex (queries take ~10 µs; a blocked path ~30 ms).
class PickMotionPlanner {
 public:
  /// `checker` holds the robot of `model` and the cell's static obstacles. Throws
  /// std::invalid_argument when the model has no tool0 or the limits are not 6 joints.
  PickMotionPlanner(motion::RobotModel model, motion::CollisionChecker checker, PickMotionPlannerOptions options = {});
  /// The planner of a gripper with interchangeable cups: checked with all of them (their
  /// envelope) and holding one planner per cup (ForPad), each checked against the cell that
  /// `make_cell` builds around MountedPadModel(model, pad). Throws as the constructor.
  static std::shared_ptr<const PickMotionPlanner> WithCups(
      const motion::RobotModel& model, const std::function<motion::CollisionChecker(const motion::RobotModel&)>& make_cell,
      const PickMotionPlannerOptions& options = {});
  ~PickMotionPlanner();

  const motion::RobotModel& model() const { return model_; }
  const motion::UrKinematics& kinematics() const { return kinematics_; }
  const PickMotionPlannerOptions& options() const { return options_; }
  /// The planner with only `pad`'s cup mounted (WithCups), else this one: what a suction plan,
  /// and every move while its cup is on, is checked with.
  const PickMotionPlanner& ForPad(plants::PadSize pad) const;
  /// The fixed pose of `frame` in the flange tool0 (cached per frame name).
  Eigen::Isometry3d FrameInFlange(const std::string& frame) const;
  /// Forward kinematics of `frame` in R.
  Eigen::Isometry3d CalcFramePose(const std::string& frame, const motion::Vector6d& q) const;

  /// The collision-free IK solution nearest `seed` that puts `frame` at X_RF. With `free_yaw` the
  /// target may turn about its z axis (free_yaw_samples steps); `symmetric_yaw` allows only a
  /// half turn (a parallel jaw). Never throws for unreachable or colliding targets (ok = false).
  FrameIk Solve(const std::string& frame, const Eigen::Isometry3d& X_RF, const motion::Vector6d& seed,
                bool free_yaw = false, bool symmetric_yaw = false) const;
  /// Whether q (with the fingers at finger_position) is free of collisions.
  bool IsCollisionFree(const motion::Vector6d& q) const;
  /// The straight line of `frame` from X_a (= FK(q_a)) to X_b as dense IK samples, checked for
  /// collisions unless check_collisions is false; the last `unchecked_end` metres (an approach:
  /// the pad meets the part there, which may lie on the bin floor) and the first
  /// `unchecked_start` metres (a lift from there) are not checked.
  JointPath PlanLine(const std::string& frame, const Eigen::Isometry3d& X_a, const Eigen::Isometry3d& X_b,
                     const motion::Vector6d& q_a, bool check_collisions = true, double unchecked_end = 0.0,
                     double unchecked_start = 0.0) const;
  /// Whether the straight joint-space move q_a -> q_b (what a movej does) is free of the cell,
  /// checked as a path (check_step); `why` gets the collision when it is not.
  bool IsStraightMoveFree(const motion::Vector6d& q_a, const motion::Vector6d& q_b, std::string* why = nullptr) const;
  /// A collision-free joint path q_a -> q_b: straight when free, else around the obstacles
  /// (seeded OMPL RRTConnect, motion::PlanCollisionFreePath).
  JointPath PlanJoint(const motion::Vector6d& q_a, const motion::Vector6d& q_b, std::uint64_t seed) const;

 private:
  struct Shared;
  motion::RobotModel model_;
  motion::UrKinematics kinematics_;
  PickMotionPlannerOptions options_;
  std::unique_ptr<Shared> shared_;
  std::array<std::shared_ptr<const PickMotionPlanner>, 3> cups_;  // by PadSize; empty: none
};

}  // namespace tracepick::pick
