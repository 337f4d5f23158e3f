// Numeric IK (NumericIkSolver) on the UR10 chain base_link -> tool0. Goal: median <= 200 us and
// >= 99.9 % solved within 1e-6 m / 1e-5 rad (TRAC-IK: 99.33 % in 0.36 ms; KDL: 14.9 % in
// 4.29 ms, on their UR10 benchmark). Run:
//   build/benchmarks/ik_benchmarks --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
// Each benchmark cycles through kNumCases pre-generated reachable targets (FK of random joints
// within the limits) with random seeds (also within them): ur10_default for BM_NumericIK and
// BM_NumericIKFreeYaw, thesis_table_4_1 for BM_NumericIKThesisLimits. Before timing, one pass
// over every case gives the counters: success_rate (solved, and checked here by FK), the
// per-query latency quantiles (p50_us, p99_us, max_us), restarts and iterations.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <random>
#include <vector>

#include <benchmark/benchmark.h>

#include "tracepick/systems/motion/ik/numeric_ik_solver.h"
#include "tracepick/systems/motion/kinematics/joint_limits.h"
#include "tracepick/systems/motion/kinematics/kinematic_chain.h"
#include "tracepick/systems/motion/kinematics/models_directory.h"
#include "tracepick/systems/motion/kinematics/robot_model.h"

namespace tracepick::motion {
namespace {

constexpr int kNumCases = 10000;

const KinematicChain& Tool0Chain() {
  static const KinematicChain chain(RobotModel::FromUrdfFile(FindModelFile("ur10/ur10.urdf")), "base_link", "tool0");
  return chain;
}

struct Cases {
  std::vector<Eigen::Isometry3d> X;
  std::vector<Eigen::VectorXd> seed;
};

Eigen::VectorXd RandomIn(const JointLimits& limits, std::mt19937_64* rng) {
  Eigen::VectorXd q(limits.size());
  for (int i = 0; i < limits.size(); ++i) {
    q[i] = std::uniform_real_distribution<double>(limits.lower()[i], limits.upper()[i])(*rng);
  }
  return q;
}

// free_yaw: each target also turned about its own z by a random angle.
Cases MakeCases(const JointLimits& limits, bool free_yaw, std::uint64_t seed) {
  Cases cases;
  std::mt19937_64 rng(seed);
  for (int k = 0; k < kNumCases; ++k) {
    Eigen::Isometry3d X = Tool0Chain().CalcPose(RandomIn(limits, &rng));
    if (free_yaw) {
      X = X * Eigen::AngleAxisd(std::uniform_real_distribution<double>(-M_PI, M_PI)(rng), Eigen::Vector3d::UnitZ());
    }
    cases.X.push_back(X);
    cases.seed.push_back(RandomIn(limits, &rng));
  }
  return cases;
}

// One pass over every case before timing, checking each solution independently.
void CheckAll(const NumericIkSolver& solver, const Cases& cases, IkMode mode, benchmark::State& state) {
  std::vector<double> micros;
  micros.reserve(kNumCases);
  int solved = 0;
  double restarts = 0, iterations = 0, sqp_evaluations = 0;
  int max_restarts = 0;
  for (int k = 0; k < kNumCases; ++k) {
    const auto t0 = std::chrono::steady_clock::now();
    const NumericIkResult result = solver.Solve(cases.X[k], cases.seed[k]);
    micros.push_back(std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - t0).count());
    restarts += result.restarts;
    max_restarts = std::max(max_restarts, result.restarts);
    iterations += result.iterations;
    sqp_evaluations += result.sqp_evaluations;
    if (!result.ok() || !solver.limits().Contains(result.q)) continue;
    const Eigen::Isometry3d X = solver.chain().CalcPose(result.q);
    const double position_error = (X.translation() - cases.X[k].translation()).norm();
    const Eigen::Vector3d z = X.linear().col(2), z_target = cases.X[k].linear().col(2);
    const double rotation_error = mode == IkMode::kFullPose
                                      ? Eigen::AngleAxisd(X.linear().transpose() * cases.X[k].linear()).angle()
                                      : std::atan2(z.cross(z_target).norm(), z.dot(z_target));
    solved += position_error <= 1e-6 && rotation_error <= 1e-5;
  }
  std::sort(micros.begin(), micros.end());
  state.counters["cases"] = kNumCases;
  state.counters["success_rate"] = double(solved) / kNumCases;
  state.counters["mean_restarts"] = restarts / kNumCases;
  state.counters["max_restarts"] = max_restarts;
  state.counters["mean_iterations"] = iterations / kNumCases;
  state.counters["mean_sqp_evals"] = sqp_evaluations / kNumCases;
  state.counters["p50_us"] = micros[kNumCases / 2];
  state.counters["p99_us"] = micros[kNumCases * 99 / 100];
  state.counters["max_us"] = micros.back();
}

void RunBenchmark(benchmark::State& state, IkMode mode, const JointLimits& limits, const Cases& cases) {
  NumericIkOptions options;
  options.mode = mode;
  const NumericIkSolver solver(Tool0Chain(), limits, options);
  CheckAll(solver, cases, mode, state);
  int i = 0;
  for (auto _ : state) {
    NumericIkResult result = solver.Solve(cases.X[i], cases.seed[i]);
    benchmark::DoNotOptimize(result);
    if (++i == kNumCases) i = 0;
  }
}

void BM_NumericIK(benchmark::State& state) {
  static const Cases cases = MakeCases(JointLimits::Ur10Default(), false, 2025);
  RunBenchmark(state, IkMode::kFullPose, JointLimits::Ur10Default(), cases);
}
BENCHMARK(BM_NumericIK)->Unit(benchmark::kMicrosecond);

// Suction picks: the target turned about tool z by a random angle, solved with that rotation
// free (position and tool z axis only).
void BM_NumericIKFreeYaw(benchmark::State& state) {
  static const Cases cases = MakeCases(JointLimits::Ur10Default(), true, 2026);
  RunBenchmark(state, IkMode::kFreeYaw, JointLimits::Ur10Default(), cases);
}
BENCHMARK(BM_NumericIKFreeYaw)->Unit(benchmark::kMicrosecond);

// The thesis table 4.1 limits (shoulder pan within 0.066 rad): targets and seeds from inside
// that set. Newton stalls at the bounds here, so this one exercises the SLSQP fallback.
void BM_NumericIKThesisLimits(benchmark::State& state) {
  static const Cases cases = MakeCases(JointLimits::ThesisTable41(), false, 2027);
  RunBenchmark(state, IkMode::kFullPose, JointLimits::ThesisTable41(), cases);
}
BENCHMARK(BM_NumericIKThesisLimits)->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace tracepick::motion

BENCHMARK_MAIN();
