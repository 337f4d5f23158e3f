// Kinematics benchmarks: analytic UR10 IK (all solutions), URDF-chain FK and Jacobian.
//   build/benchmarks/kinematics_benchmarks --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
// BM_AnalyticIK cycles through 100 000 reachable poses (FK of random joints within ur10_default)
// and first checks all of them once: its counters give the success rate (the original joints
// found, within 2 pi) and the worst FK error of any returned solution over the whole set.
#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

#include <benchmark/benchmark.h>

#include "tracepick/systems/motion/kinematics/joint_limits.h"
#include "tracepick/systems/motion/kinematics/kinematic_chain.h"
#include "tracepick/systems/motion/kinematics/models_directory.h"
#include "tracepick/systems/motion/kinematics/robot_model.h"
#include "tracepick/systems/motion/kinematics/ur_kinematics.h"

namespace tracepick::motion {
namespace {

constexpr int kNumPoses = 100000;

struct PoseSet {
  std::vector<Vector6d> q;
  std::vector<Eigen::Isometry3d> X;
};

const PoseSet& Poses() {
  static const PoseSet set = [] {
    PoseSet s;
    const UrKinematics ur;
    const JointLimits limits = JointLimits::Ur10Default();
    std::mt19937_64 rng(2024);
    for (int i = 0; i < kNumPoses; ++i) {
      Vector6d q;
      for (int j = 0; j < 6; ++j) q[j] = std::uniform_real_distribution<double>(limits.lower()[j], limits.upper()[j])(rng);
      s.q.push_back(q);
      s.X.push_back(ur.CalcFlangePose(q));
    }
    return s;
  }();
  return set;
}

struct Check {
  double success_rate = 0, max_position_error = 0, max_rotation_error = 0, solutions_per_pose = 0;
};

// One pass over every pose, outside the timed loop.
const Check& OneShotCheck() {
  static const Check check = [] {
    Check c;
    const UrKinematics ur;
    const JointLimits limits = JointLimits::Ur10Default();
    const PoseSet& set = Poses();
    int found = 0;
    long solutions = 0;
    for (int i = 0; i < kNumPoses; ++i) {
      const UrIkResult result = ur.SolveFlange(set.X[i], Vector6d::Zero(), limits);
      bool has_original = false;
      double position_error = 0, rotation_error = 0;
      for (const UrIkSolution& s : result) {
        const Eigen::Isometry3d X = ur.CalcFlangePose(s.q);
        position_error = std::max(position_error, (X.translation() - set.X[i].translation()).norm());
        rotation_error = std::max(rotation_error, Eigen::AngleAxisd(X.linear().transpose() * set.X[i].linear()).angle());
        double worst = 0;
        for (int j = 0; j < 6; ++j) worst = std::max(worst, std::abs(std::remainder(s.q[j] - set.q[i][j], 2 * M_PI)));
        has_original = has_original || worst < 1e-6;
      }
      // A success: the original joints come back and every solution reproduces the pose.
      found += has_original && position_error < 1e-9 && rotation_error < 1e-9;
      c.max_position_error = std::max(c.max_position_error, position_error);
      c.max_rotation_error = std::max(c.max_rotation_error, rotation_error);
      solutions += result.size();
    }
    c.success_rate = double(found) / kNumPoses;
    c.solutions_per_pose = double(solutions) / kNumPoses;
    return c;
  }();
  return check;
}

void BM_AnalyticIK(benchmark::State& state) {
  const UrKinematics ur;
  const JointLimits limits = JointLimits::Ur10Default();
  const PoseSet& set = Poses();
  const Check& check = OneShotCheck();
  const Vector6d seed = Vector6d::Zero();
  int i = 0;
  for (auto _ : state) {
    UrIkResult result = ur.SolveFlange(set.X[i], seed, limits);
    benchmark::DoNotOptimize(result);
    if (++i == kNumPoses) i = 0;
  }
  state.counters["poses"] = kNumPoses;
  state.counters["success_rate"] = check.success_rate;
  state.counters["max_fk_error_m"] = check.max_position_error;
  state.counters["max_fk_error_rad"] = check.max_rotation_error;
  state.counters["solutions_per_pose"] = check.solutions_per_pose;
}
BENCHMARK(BM_AnalyticIK);

// The same through a tool offset (tcp_s), as the pick pipeline calls it.
void BM_AnalyticIKToolFrame(benchmark::State& state) {
  const UrKinematics ur;
  const JointLimits limits = JointLimits::Ur10Default();
  Eigen::Isometry3d X_ES = Eigen::Isometry3d::Identity();
  X_ES.translation() << 0.045, 0.0, 0.16;
  std::vector<Eigen::Isometry3d> targets;
  for (int k = 0; k < 4096; ++k) targets.push_back(Poses().X[k] * X_ES);
  size_t i = 0;
  for (auto _ : state) {
    UrIkResult result = ur.SolveTool(targets[i], X_ES, Vector6d::Zero(), limits);
    benchmark::DoNotOptimize(result);
    if (++i == targets.size()) i = 0;
  }
}
BENCHMARK(BM_AnalyticIKToolFrame);

void BM_DhForwardKinematics(benchmark::State& state) {
  const UrKinematics ur;
  const PoseSet& set = Poses();
  int i = 0;
  for (auto _ : state) {
    Eigen::Isometry3d X = ur.CalcFlangePose(set.q[i & 4095]);
    benchmark::DoNotOptimize(X);
    ++i;
  }
}
BENCHMARK(BM_DhForwardKinematics);

const RobotModel& Model() {
  static const RobotModel model = RobotModel::FromUrdfFile(FindModelFile("ur10/ur10.urdf"));
  return model;
}

// URDF chain base_link -> tcp_s (fixed joints folded in).
void BM_ForwardKinematics(benchmark::State& state) {
  const KinematicChain chain(Model(), "base_link", "tcp_s");
  const PoseSet& set = Poses();
  int i = 0;
  for (auto _ : state) {
    Eigen::Isometry3d X = chain.CalcPose(set.q[i & 4095]);
    benchmark::DoNotOptimize(X);
    ++i;
  }
}
BENCHMARK(BM_ForwardKinematics);

void BM_Jacobian(benchmark::State& state) {
  const KinematicChain chain(Model(), "base_link", "tcp_s");
  const PoseSet& set = Poses();
  Eigen::Matrix<double, 6, 6> J;
  Eigen::Isometry3d X;
  int i = 0;
  for (auto _ : state) {
    chain.CalcPoseAndJacobian(set.q[i & 4095], &X, J);
    benchmark::DoNotOptimize(J);
    benchmark::DoNotOptimize(X);
    ++i;
  }
}
BENCHMARK(BM_Jacobian);

}  // namespace
}  // namespace tracepick::motion

BENCHMARK_MAIN();
