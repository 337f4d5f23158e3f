#pragma once
// A PickMotionPlanner for the default simulated cell (UR10, table, bin), shared by the pick tests.
#include <memory>

#include "tracepick/common/frames.h"
#include "tracepick/systems/motion/kinematics/models_directory.h"
#include "tracepick/systems/pick/pick_motion_planner.h"

namespace tracepick::pick::testing {

// The default cell's table and bin (inner 0.6 x 0.4 x 0.2 m at (0.75, 0), 1 cm walls) around `model`.
inline motion::CollisionChecker DefaultCell(const motion::RobotModel& model) {
  motion::CollisionChecker checker(model);
  checker.AddEnvironmentObject("table", motion::Geometry::Box(2.0, 2.0, 0.05),
                               Eigen::Isometry3d(Eigen::Translation3d(0.3, 0.0, -0.025)));
  checker.AllowCollision("base_link", "table");
  checker.AddBin("bin", Eigen::Isometry3d(Eigen::Translation3d(0.75, 0.0, 0.01)), Eigen::Vector3d(0.6, 0.4, 0.2), 0.01);
  return checker;
}

inline std::shared_ptr<const PickMotionPlanner> DefaultCellPlanner() {
  static const std::shared_ptr<const PickMotionPlanner> planner = [] {
    const motion::RobotModel model = motion::RobotModel::FromUrdfFile(motion::FindModelFile("ur10/ur10.urdf"));
    return std::make_shared<const PickMotionPlanner>(model, DefaultCell(model));
  }();
  return planner;
}

}  // namespace tracepick::pick::testing
