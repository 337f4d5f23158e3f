// One bin pick on the UR10 with the modular gripper's suction cup (tcp_s): home -> pre-grasp
// (joint space), pre-grasp -> grasp and grasp -> lift (straight tool lines), lift -> place (joint
// space, around obstacles when the straight path collides). Every segment is checked for collisions against a table and the bin. Prints each
// segment and exits non-zero if any step fails.

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <exception>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "tracepick/systems/motion/cartesian/cartesian_line.h"
#include "tracepick/systems/motion/collision/collision_checker.h"
#include "tracepick/systems/motion/kinematics/joint_limits.h"
#include "tracepick/systems/motion/kinematics/models_directory.h"
#include "tracepick/systems/motion/kinematics/robot_model.h"
#include "tracepick/systems/motion/kinematics/ur_kinematics.h"
#include "tracepick/systems/motion/planning/collision_free_path.h"
#include "tracepick/systems/motion/trajectory/path_trajectory.h"
#include "tracepick/systems/motion/trajectory/trajectory_planner.h"

namespace tracepick::motion {
namespace {

constexpr double kFingers = 0.02;        // finger_left_joint opening (m) for every check
constexpr double kSampleDt = 0.01;       // s, joint-space trajectory samples for the check
constexpr double kCheckStep = 0.005;     // m, largest geometry motion between collision checks
constexpr double kRadToDeg = 180.0 / M_PI;

Eigen::Isometry3d ToolDownAt(const Eigen::Vector3d& p) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear() = Eigen::AngleAxisd(M_PI, Eigen::Vector3d::UnitX()).toRotationMatrix();
  X.translation() = p;
  return X;
}

Eigen::VectorXd WithFingers(const Eigen::VectorXd& q6) {
  Eigen::VectorXd q(7);
  q << q6, kFingers;
  return q;
}

std::string Degrees(const Eigen::VectorXd& q) {
  std::string out = "[";
  char buffer[32];
  for (int i = 0; i < q.size(); ++i) {
    std::snprintf(buffer, sizeof(buffer), "%s%8.2f", i ? ", " : "", q[i] * kRadToDeg);
    out += buffer;
  }
  return out + "]";
}

// The first IK solution (nearest the seed first) whose configuration is collision-free.
std::optional<Eigen::VectorXd> SolveCollisionFree(const UrKinematics& kinematics, CollisionChecker* checker,
                                                  const Eigen::Isometry3d& X_RT, const Eigen::Isometry3d& X_ET,
                                                  const Vector6d& seed, const JointLimits& limits,
                                                  const char* what) {
  const UrIkResult ik = kinematics.SolveTool(X_RT, X_ET, seed, limits);
  if (!ik.ok()) {
    std::printf("IK %s: no solution: %s\n", what, ik.reason());
    return std::nullopt;
  }
  for (int i = 0; i < ik.size(); ++i) {
    const Eigen::VectorXd q = ik[i].q;
    const CollisionResult collision = checker->CheckConfiguration(WithFingers(q));
    if (!collision.in_collision) {
      std::printf("IK %s: solution %d of %d (branch %d) is collision-free: %s deg\n", what, i + 1, ik.size(),
                  ik[i].configuration, Degrees(q).c_str());
      return q;
    }
    std::printf("IK %s: solution %d of %d collides: %s\n", what, i + 1, ik.size(), collision.ToString().c_str());
  }
  std::printf("IK %s: every solution collides\n", what);
  return std::nullopt;
}

struct Segment {
  std::string name;
  double duration = 0.0;
  bool collision_free = false;
  std::vector<Eigen::VectorXd> waypoints;
};

void Print(const Segment& segment) {
  std::printf("segment %-22s duration %6.3f s, collision-free: %s, %zu waypoint(s)\n", segment.name.c_str(),
              segment.duration, segment.collision_free ? "yes" : "no", segment.waypoints.size());
  // Lines have one waypoint per 2 mm: print every 10th and the last.
  const size_t n = segment.waypoints.size();
  const size_t stride = n > 12 ? 10 : 1;
  for (size_t i = 0; i < n; ++i) {
    if (i % stride == 0 || i + 1 == n) {
      std::printf("    q[%3zu] = %s deg\n", i, Degrees(segment.waypoints[i]).c_str());
    }
  }
}

PathCheckResult CheckSamples(CollisionChecker* checker, const Eigen::MatrixXd& positions6) {
  Eigen::MatrixXd positions(7, positions6.cols());
  positions.topRows(6) = positions6;
  positions.row(6).setConstant(kFingers);
  return checker->CheckTrajectory(positions, kCheckStep);
}

void ReportCollision(const PathCheckResult& check) {
  if (check.in_collision) {
    std::printf("    collision at segment %d, s = %.3f:\n%s\n", check.segment, check.fraction,
                check.collision.ToString().c_str());
  }
}

// The straight joint path when it is free, else a path around the obstacles (OMPL RRTConnect),
// time-parameterized with stops at its waypoints.
std::optional<Segment> JointMotion(const std::string& name, const Eigen::VectorXd& q_a, const Eigen::VectorXd& q_b,
                                   const JointLimits& limits, CollisionChecker* checker) {
  const CollisionFreePathResult path =
      PlanCollisionFreePath(checker, WithFingers(q_a), WithFingers(q_b), limits, CollisionFreePathOptions());
  if (!path.ok) {
    std::printf("segment %-22s no collision-free path: %s\n", name.c_str(), path.reason.c_str());
    return std::nullopt;
  }
  std::vector<Eigen::VectorXd> waypoints;
  for (const Eigen::VectorXd& q : path.waypoints) waypoints.push_back(q.head(6));
  const JointTrajectory trajectory =
      PlanPath(waypoints, KinematicLimits(limits.velocity(), limits.acceleration()));
  const JointTrajectory::Samples samples = trajectory.Sample(kSampleDt);
  const PathCheckResult check = CheckSamples(checker, samples.position);
  Segment segment{name, trajectory.duration(), !check.in_collision, waypoints};
  std::printf("  %s\n", path.reason.c_str());
  Print(segment);
  ReportCollision(check);
  return segment;
}

std::optional<Segment> LineMotion(const std::string& name, const UrKinematics& kinematics,
                                  const Eigen::Isometry3d& X_ET, const Eigen::Isometry3d& X_a,
                                  const Eigen::Isometry3d& X_b, const Eigen::VectorXd& q_a, const JointLimits& limits,
                                  CollisionChecker* checker) {
  const CartesianLineResult line = PlanCartesianLine(kinematics, X_ET, X_a, X_b, q_a, limits);
  if (!line.ok) {
    std::printf("segment %-22s Cartesian line failed: %s\n", name.c_str(), line.reason.c_str());
    return std::nullopt;
  }
  Eigen::MatrixXd positions(6, line.waypoints.size());
  for (size_t i = 0; i < line.waypoints.size(); ++i) positions.col(i) = line.waypoints[i];
  const PathCheckResult check = CheckSamples(checker, positions);
  // Timed along the line without stopping at its samples, at half the joint limits (a gentle
  // approach): PathTrajectory keeps every joint within them.
  const PathTrajectory timed(line.waypoints, KinematicLimits(0.5 * limits.velocity(), 0.5 * limits.acceleration()));
  Segment segment{name, timed.duration(), !check.in_collision, line.waypoints};
  Print(segment);
  ReportCollision(check);
  return segment;
}

int Run() {
  const RobotModel model = RobotModel::FromUrdfFile(FindModelFile("ur10/ur10.urdf"));
  const UrKinematics kinematics;
  const JointLimits limits = JointLimits::Ur10Default();
  const Eigen::Isometry3d X_ET = model.CalcFixedPose("tool0", "tcp_s");

  // Scene, in base_link (the robot's root and the IK base frame): the base stands on a table
  // whose top is the plane z = 0 (base_link's collision cylinder starts there, so base_link vs
  // table is allowed); the bin stands on the table in front of the robot.
  CollisionChecker checker(model);
  const Eigen::Vector3d table_size(2.0, 2.0, 0.05);
  checker.AddEnvironmentObject("table", Geometry::Box(table_size.x(), table_size.y(), table_size.z()),
                               Eigen::Isometry3d(Eigen::Translation3d(0.3, 0.0, -table_size.z() / 2)));
  checker.AllowCollision("base_link", "table");
  const double wall = 0.01;
  const Eigen::Vector3d bin_inner(0.4, 0.3, 0.15);
  const Eigen::Isometry3d X_RB(Eigen::Translation3d(0.7, 0.0, wall));  // inner floor centre
  checker.AddBin("bin", X_RB, bin_inner, wall);
  std::printf("scene: table top at z = 0, bin %.2f x %.2f x %.2f m inner, floor centre at [%.2f %.2f %.2f]\n",
              bin_inner.x(), bin_inner.y(), bin_inner.z(), X_RB.translation().x(), X_RB.translation().y(),
              X_RB.translation().z());

  // Tool poses of tcp_s, pointing down.
  const Eigen::Vector3d grasp_point = X_RB.translation() + Eigen::Vector3d(0.0, 0.0, 0.02);
  const Eigen::Isometry3d X_grasp = ToolDownAt(grasp_point);
  const Eigen::Isometry3d X_pregrasp = ToolDownAt(grasp_point + Eigen::Vector3d(0.0, 0.0, 0.15));
  const Eigen::Isometry3d X_place = ToolDownAt(Eigen::Vector3d(0.3, 0.6, 0.25));

  Vector6d q_home;
  q_home << 0.0, -M_PI / 2, M_PI / 2, -M_PI / 2, -M_PI / 2, 0.0;
  const CollisionResult home_collision = checker.CheckConfiguration(WithFingers(q_home));
  if (home_collision.in_collision) {
    std::printf("home configuration collides:\n%s\n", home_collision.ToString().c_str());
    return 1;
  }
  std::printf("home: %s deg\n", Degrees(q_home).c_str());

  const auto q_pregrasp = SolveCollisionFree(kinematics, &checker, X_pregrasp, X_ET, q_home, limits, "pre-grasp");
  if (!q_pregrasp) return 1;
  const auto q_place = SolveCollisionFree(kinematics, &checker, X_place, X_ET, *q_pregrasp, limits, "place");
  if (!q_place) return 1;

  std::vector<Segment> segments;
  const auto to_pregrasp = JointMotion("home -> pre-grasp", q_home, *q_pregrasp, limits, &checker);
  if (!to_pregrasp) return 1;
  segments.push_back(*to_pregrasp);
  const auto approach =
      LineMotion("pre-grasp -> grasp", kinematics, X_ET, X_pregrasp, X_grasp, *q_pregrasp, limits, &checker);
  if (!approach) return 1;
  segments.push_back(*approach);
  const auto lift =
      LineMotion("grasp -> lift", kinematics, X_ET, X_grasp, X_pregrasp, approach->waypoints.back(), limits, &checker);
  if (!lift) return 1;
  segments.push_back(*lift);
  const auto to_place = JointMotion("lift -> place", lift->waypoints.back(), *q_place, limits, &checker);
  if (!to_place) return 1;
  segments.push_back(*to_place);

  double total = 0.0;
  bool all_free = true;
  for (const Segment& segment : segments) {
    total += segment.duration;
    all_free = all_free && segment.collision_free;
  }
  if (!all_free) {
    std::printf("pick motion FAILED: a segment is in collision\n");
    return 1;
  }
  std::printf("collision-free pick motion planned: total time %.3f s\n", total);
  return 0;
}

}  // namespace
}  // namespace tracepick::motion

int main(int argc, char** argv) {
  if (argc > 1) {
    const bool help = std::string(argv[1]) == "--help" || std::string(argv[1]) == "-h";
    std::fprintf(help ? stdout : stderr,
                 "usage: %s\nPlans and prints a collision-free UR10 suction pick over a bin: home -> pre-grasp "
                 "(joint space, around obstacles if needed) -> grasp -> lift (straight tool lines) -> place.\n",
                 argv[0]);
    return help ? 0 : 2;
  }
  try {
    return tracepick::motion::Run();
  } catch (const std::exception& e) {
    std::fprintf(stderr, "pick_motion_example: %s\n", e.what());
    return 1;
  }
}
