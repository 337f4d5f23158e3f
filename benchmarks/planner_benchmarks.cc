// Collision-free path planning: the UR10 on its table moving the tool from one side of a
// 0.55 m wall to the other (the straight joint path sweeps through the wall), planned by OMPL's
// RRTConnect with the FCL checker and shortcut (PlanCollisionFreePath), one seed per iteration.
//   build/benchmarks/planner_benchmarks --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
// Counters: success (fraction of plans found), iterations (RRTConnect loop turns per plan),
// waypoints (after shortcutting).
#include <cmath>

#include <benchmark/benchmark.h>

#include "tracepick/systems/motion/collision/collision_checker.h"
#include "tracepick/systems/motion/kinematics/joint_limits.h"
#include "tracepick/systems/motion/kinematics/models_directory.h"
#include "tracepick/systems/motion/kinematics/robot_model.h"
#include "tracepick/systems/motion/kinematics/ur_kinematics.h"
#include "tracepick/systems/motion/planning/collision_free_path.h"

namespace tracepick::motion {
namespace {

Eigen::Isometry3d Translation(double x, double y, double z) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.translation() = Eigen::Vector3d(x, y, z);
  return X;
}

Eigen::VectorXd ToolDownAt(const RobotModel& model, const Eigen::Vector3d& p) {
  Eigen::Isometry3d X_BT = Eigen::Isometry3d::Identity();
  X_BT.linear() = Eigen::AngleAxisd(M_PI, Eigen::Vector3d::UnitX()).toRotationMatrix();
  X_BT.translation() = p;
  Vector6d seed;
  seed << 0, -M_PI / 2, M_PI / 2, -M_PI / 2, -M_PI / 2, 0;
  const UrIkResult ik = UrKinematics().SolveTool(X_BT, model.CalcFixedPose("tool0", "tcp"), seed,
                                                 JointLimits::Ur10Default());
  Eigen::VectorXd q(7);
  q << ik.best().q, 0.01;
  return q;
}

void BM_CollisionFreePlan(benchmark::State& state) {
  const RobotModel model = RobotModel::FromUrdfFile(FindModelFile("ur10/ur10.urdf"));
  CollisionChecker checker(model);
  checker.AddEnvironmentObject("table", Geometry::Box(4.0, 4.0, 0.05), Translation(0, 0, -0.025));
  checker.AllowCollision("base_link", "table");
  checker.AddEnvironmentObject("wall", Geometry::Box(0.5, 0.04, 0.55), Translation(-0.75, 0.0, 0.275));
  const Eigen::VectorXd a = ToolDownAt(model, {-0.7, -0.35, 0.25});
  const Eigen::VectorXd b = ToolDownAt(model, {-0.7, 0.35, 0.25});
  CollisionFreePathOptions options;
  double successes = 0, iterations = 0, waypoints = 0, plans = 0;
  for (auto _ : state) {
    options.seed = static_cast<std::uint64_t>(plans);
    const CollisionFreePathResult r = PlanCollisionFreePath(&checker, a, b, JointLimits::Ur10Default(), options);
    benchmark::DoNotOptimize(r.waypoints.data());
    successes += r.ok;
    iterations += r.planner_iterations;
    waypoints += static_cast<double>(r.waypoints.size());
    ++plans;
  }
  state.counters["success"] = successes / plans;
  state.counters["iterations"] = iterations / plans;
  state.counters["waypoints"] = waypoints / plans;
}
BENCHMARK(BM_CollisionFreePlan)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace tracepick::motion

BENCHMARK_MAIN();
