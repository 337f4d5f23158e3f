// Collision benchmarks: the UR10 with its modular gripper against a table and a bin.
//   build/benchmarks/collision_benchmarks --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
// Every benchmark cycles through 10 000 configurations drawn once, uniformly within the joint
// limits (+-2 pi per arm joint, so most put some link into the table or the arm into itself);
// "in_collision" is the fraction of them in collision ("pairs": colliding pairs per
// configuration), from one untimed pass over the set. BM_CollisionCheck is the full query
// (FK, broadphase, every narrowphase pair, self collision included, all colliding pairs
// reported into a reused result); BM_IsInCollision stops at the first pair. The "Acm"
// variants first apply ComputeDefaultAllowedPairs(10000), as a MoveIt-style setup would.
// "AboveTable" draws the shoulder lift in [-pi, 0] so the arm stays mostly above the table.
#include <cmath>
#include <random>
#include <vector>

#include <benchmark/benchmark.h>

#include "tracepick/systems/motion/collision/collision_checker.h"
#include "tracepick/systems/motion/collision/robot_link_poses.h"
#include "tracepick/systems/motion/kinematics/joint_limits.h"
#include "tracepick/systems/motion/kinematics/models_directory.h"
#include "tracepick/systems/motion/kinematics/robot_model.h"
#include "tracepick/systems/motion/kinematics/ur_kinematics.h"

namespace tracepick::motion {
namespace {

constexpr int kNumConfigurations = 10000;

const RobotModel& Model() {
  static const RobotModel model = RobotModel::FromUrdfFile(FindModelFile("ur10/ur10.urdf"));
  return model;
}

Eigen::Isometry3d Translation(double x, double y, double z) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.translation() = Eigen::Vector3d(x, y, z);
  return X;
}

// Table top at z = 0 (the base stands on it) and a 0.4 x 0.5 x 0.25 m bin in front.
CollisionChecker MakeScene(bool sampled_acm) {
  CollisionChecker checker(Model());
  checker.AddEnvironmentObject("table", Geometry::Box(4.0, 4.0, 0.05), Translation(0, 0, -0.025));
  checker.AllowCollision("base_link", "table");
  checker.AddBin("bin", Translation(-0.75, -0.16, 0.01), Eigen::Vector3d(0.4, 0.5, 0.25), 0.01);
  if (sampled_acm) checker.AllowCollisions(checker.ComputeDefaultAllowedPairs(10000, 1));
  return checker;
}

// q with the jaw tips (tcp) at p, tool pointing down, nearest to the usual picking pose.
Eigen::VectorXd ToolDownAt(const Eigen::Vector3d& p) {
  Eigen::Isometry3d X_BT = Eigen::Isometry3d::Identity();
  X_BT.linear() = Eigen::AngleAxisd(M_PI, Eigen::Vector3d::UnitX()).toRotationMatrix();
  X_BT.translation() = p;
  Vector6d seed;
  seed << 0, -M_PI / 2, M_PI / 2, -M_PI / 2, -M_PI / 2, 0;
  const UrIkResult ik = UrKinematics().SolveTool(X_BT, Model().CalcFixedPose("tool0", "tcp"), seed, JointLimits::Ur10Default());
  Eigen::VectorXd q(7);
  q << ik.best().q, 0.01;
  return q;
}

std::vector<Eigen::VectorXd> Configurations(bool above_table) {
  const RobotLinkPoses poses(Model());
  std::mt19937_64 rng(2024);
  std::vector<Eigen::VectorXd> qs;
  for (int k = 0; k < kNumConfigurations; ++k) {
    Eigen::VectorXd q(poses.num_positions());
    for (int i = 0; i < q.size(); ++i) {
      q[i] = std::uniform_real_distribution<double>(poses.lower_limits()[i], poses.upper_limits()[i])(rng);
    }
    if (above_table) q[1] = std::uniform_real_distribution<double>(-M_PI, 0.0)(rng);
    qs.push_back(q);
  }
  return qs;
}

const std::vector<Eigen::VectorXd>& Uniform() {
  static const std::vector<Eigen::VectorXd> qs = Configurations(false);
  return qs;
}

const std::vector<Eigen::VectorXd>& AboveTable() {
  static const std::vector<Eigen::VectorXd> qs = Configurations(true);
  return qs;
}

// One untimed pass over the whole set: the fraction in collision and colliding pairs per
// configuration (exact, whatever the number of timed iterations).
void SetCounters(benchmark::State& state, CollisionChecker* checker, const std::vector<Eigen::VectorXd>& qs) {
  CollisionResult result;
  long hits = 0, pairs = 0;
  for (const Eigen::VectorXd& q : qs) {
    checker->CheckConfiguration(q, &result);
    hits += result.in_collision;
    pairs += static_cast<long>(result.pairs.size());
  }
  state.counters["in_collision"] = static_cast<double>(hits) / static_cast<double>(qs.size());
  state.counters["pairs"] = static_cast<double>(pairs) / static_cast<double>(qs.size());
}

void RunCheck(benchmark::State& state, bool sampled_acm, const std::vector<Eigen::VectorXd>& qs) {
  CollisionChecker checker = MakeScene(sampled_acm);
  CollisionResult result;
  result.pairs.reserve(64);
  size_t i = 0;
  for (auto _ : state) {
    checker.CheckConfiguration(qs[i], &result);
    benchmark::DoNotOptimize(result.in_collision);
    i = i + 1 == qs.size() ? 0 : i + 1;
  }
  SetCounters(state, &checker, qs);
}

void RunFirst(benchmark::State& state, bool sampled_acm, const std::vector<Eigen::VectorXd>& qs) {
  CollisionChecker checker = MakeScene(sampled_acm);
  size_t i = 0;
  for (auto _ : state) {
    const bool hit = checker.IsInCollision(qs[i]);
    benchmark::DoNotOptimize(hit);
    i = i + 1 == qs.size() ? 0 : i + 1;
  }
  SetCounters(state, &checker, qs);
}

void BM_CollisionCheck(benchmark::State& state) { RunCheck(state, false, Uniform()); }
void BM_CollisionCheckAcm(benchmark::State& state) { RunCheck(state, true, Uniform()); }
void BM_CollisionCheckAboveTable(benchmark::State& state) { RunCheck(state, false, AboveTable()); }
void BM_IsInCollision(benchmark::State& state) { RunFirst(state, false, Uniform()); }
void BM_IsInCollisionAcm(benchmark::State& state) { RunFirst(state, true, Uniform()); }
void BM_IsInCollisionAboveTable(benchmark::State& state) { RunFirst(state, false, AboveTable()); }

// Tree FK alone (every link pose), the first step of each query.
void BM_LinkPoses(benchmark::State& state) {
  const RobotLinkPoses poses(Model());
  std::vector<Eigen::Isometry3d> X(poses.num_links());
  const auto& qs = Uniform();
  size_t i = 0;
  for (auto _ : state) {
    poses.CalcPoses(qs[i], &X);
    benchmark::DoNotOptimize(X.data());
    i = i + 1 == qs.size() ? 0 : i + 1;
  }
}

void BM_MinimumDistance(benchmark::State& state) {
  CollisionChecker checker = MakeScene(false);
  const auto& qs = AboveTable();
  size_t i = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(checker.MinimumDistance(qs[i]).distance);
    i = i + 1 == qs.size() ? 0 : i + 1;
  }
}

// A pick motion: from above the bin down to 5 cm over its floor (free), 5 mm steps.
void BM_CheckPathIntoBin(benchmark::State& state) {
  CollisionChecker checker = MakeScene(false);
  const Eigen::VectorXd above = ToolDownAt({-0.75, -0.16, 0.45}), inside = ToolDownAt({-0.75, -0.16, 0.06});
  long checks = 0, runs = 0;
  bool hit = false;
  for (auto _ : state) {
    const PathCheckResult result = checker.CheckPath(above, inside, 0.005);
    hit = hit || result.in_collision;
    checks += result.num_checks;
    ++runs;
  }
  state.counters["checks"] = static_cast<double>(checks) / static_cast<double>(runs);
  state.counters["in_collision"] = hit;
}

BENCHMARK(BM_CollisionCheck);
BENCHMARK(BM_CollisionCheckAcm);
BENCHMARK(BM_CollisionCheckAboveTable);
BENCHMARK(BM_IsInCollision);
BENCHMARK(BM_IsInCollisionAcm);
BENCHMARK(BM_IsInCollisionAboveTable);
BENCHMARK(BM_LinkPoses);
BENCHMARK(BM_MinimumDistance);
BENCHMARK(BM_CheckPathIntoBin);

}  // namespace
}  // namespace tracepick::motion

BENCHMARK_MAIN();
