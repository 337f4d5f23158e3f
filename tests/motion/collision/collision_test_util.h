#pragma once

#include <cmath>
#include <random>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include "tracepick/systems/motion/collision/collision_checker.h"
#include "tracepick/systems/motion/kinematics/joint_limits.h"
#include "tracepick/systems/motion/kinematics/models_directory.h"
#include "tracepick/systems/motion/kinematics/robot_model.h"
#include "tracepick/systems/motion/kinematics/ur_kinematics.h"

namespace tracepick::motion::test {

inline const RobotModel& Ur10Model() {
  static const RobotModel model = RobotModel::FromUrdfFile(FindModelFile("ur10/ur10.urdf"));
  return model;
}

// The checker's q: six arm joints and the finger travel (jaw gap 2 * finger).
inline Eigen::VectorXd Q(double q1, double q2, double q3, double q4, double q5, double q6, double finger = 0.01) {
  Eigen::VectorXd q(7);
  q << q1, q2, q3, q4, q5, q6, finger;
  return q;
}

// Arm straight up, and the usual picking pose (tool straight down in front of the base).
inline Eigen::VectorXd Upright() { return Q(0, -M_PI / 2, 0, -M_PI / 2, 0, 0); }
inline Eigen::VectorXd PickPose() { return Q(0, -M_PI / 2, M_PI / 2, -M_PI / 2, -M_PI / 2, 0); }

inline Eigen::Isometry3d Translation(double x, double y, double z) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.translation() = Eigen::Vector3d(x, y, z);
  return X;
}

// A 4 x 4 m table (beyond the arm's reach) whose top is the plane z = 0 of base_link.
inline void AddTable(CollisionChecker* checker) {
  checker->AddEnvironmentObject("table", Geometry::Box(4.0, 4.0, 0.05), Translation(0, 0, -0.025));
  checker->AllowCollision("base_link", "table");  // bolted onto it
}

// q putting the jaw centre (tcp) at p with the tool pointing straight down (tool0 x = base x),
// nearest to the picking pose; finger travel `finger`.
inline Eigen::VectorXd ToolDownAt(const Eigen::Vector3d& p, double finger = 0.01) {
  static const Eigen::Isometry3d X_ET = Ur10Model().CalcFixedPose("tool0", "tcp");
  Eigen::Isometry3d X_BT = Eigen::Isometry3d::Identity();
  X_BT.linear() = Eigen::AngleAxisd(M_PI, Eigen::Vector3d::UnitX()).toRotationMatrix();
  X_BT.translation() = p;
  const Vector6d seed = PickPose().head<6>();
  const UrIkResult ik = UrKinematics().SolveTool(X_BT, X_ET, seed, JointLimits::Ur10Default());
  EXPECT_TRUE(ik.ok()) << ik.reason();
  Eigen::VectorXd q(7);
  q << ik.best().q, finger;
  return q;
}

// Uniform within the joint limits (continuous joints in [-pi, pi]).
inline Eigen::VectorXd RandomConfiguration(const RobotLinkPoses& poses, std::mt19937_64* rng) {
  Eigen::VectorXd q(poses.num_positions());
  for (int i = 0; i < q.size(); ++i) {
    const double lo = std::isfinite(poses.lower_limits()[i]) ? poses.lower_limits()[i] : -M_PI;
    const double hi = std::isfinite(poses.upper_limits()[i]) ? poses.upper_limits()[i] : M_PI;
    q[i] = std::uniform_real_distribution<double>(lo, hi)(*rng);
  }
  return q;
}

// Points on the surface of a shape in its frame G: box corners and face centres, cylinder rim
// points, sphere poles; the extreme points of each, where motion is largest.
inline std::vector<Eigen::Vector3d> SurfacePoints(const Geometry& g) {
  std::vector<Eigen::Vector3d> points;
  switch (g.type) {
    case GeometryType::kBox:
      for (int i = 0; i < 8; ++i) {
        points.emplace_back((i & 1 ? 0.5 : -0.5) * g.box_size.x(), (i & 2 ? 0.5 : -0.5) * g.box_size.y(),
                            (i & 4 ? 0.5 : -0.5) * g.box_size.z());
      }
      break;
    case GeometryType::kCylinder:
      for (int k = 0; k < 8; ++k) {
        const double a = k * M_PI / 4;
        for (double z : {-0.5 * g.length, 0.5 * g.length}) points.emplace_back(g.radius * std::cos(a), g.radius * std::sin(a), z);
      }
      break;
    case GeometryType::kSphere:
      for (int k = 0; k < 3; ++k) {
        points.push_back(g.radius * Eigen::Vector3d::Unit(k));
        points.push_back(-g.radius * Eigen::Vector3d::Unit(k));
      }
      break;
    case GeometryType::kMesh: break;
  }
  return points;
}

}  // namespace tracepick::motion::test
